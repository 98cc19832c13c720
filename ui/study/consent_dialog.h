#pragma once

#include <QCheckBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QLineEdit>
#include <vector>

#include "core/store/consent_form.h"
#include "core/store/consent_store.h"

namespace acrl {
namespace ui {

/// Shows the consent form to the participant, who ticks every item and types their name;
/// the experimenter then confirms. OK stays disabled until all of that is done. The dialog
/// only collects: the caller stores the record in the consent store.
class ConsentDialog : public QDialog {
  Q_OBJECT

 public:
  ConsentDialog(const store::ConsentForm& form, const QString& participantCode,
                QWidget* parent = nullptr);

  /// The consent as given (valid once the dialog was accepted).
  store::ConsentRecord record() const;

  QLineEdit* nameEdit() const { return m_name; }
  const std::vector<QCheckBox*>& itemBoxes() const { return m_items; }
  QCheckBox* experimenterBox() const { return m_experimenter; }
  QPushButton* okButton() const;

 private:
  void update();

  store::ConsentForm m_form;
  QString m_code;
  std::vector<QCheckBox*> m_items;
  QLineEdit* m_name;
  QCheckBox* m_experimenter;
  QDialogButtonBox* m_buttons;
};

}  // namespace ui
}  // namespace acrl
