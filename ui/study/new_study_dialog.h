#pragma once

#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QLabel>
#include <QLineEdit>

namespace acrl {
namespace ui {

/// What a new study needs: its name, its seed, its consent form and the arm it runs (Simbody
/// physics by default, or the kinematic ideal servo). OK stays disabled, with the reason under
/// the fields, until the name is typed and the seed is a whole number. The dialog only
/// collects: the study runner creates the study.
///
/// GUI thread only.
class NewStudyDialog : public QDialog {
  Q_OBJECT

 public:
  /// `seed`: the suggested study seed.
  NewStudyDialog(quint64 seed, QWidget* parent = nullptr);

  QString name() const { return m_name->text().trimmed(); }
  quint64 seed() const { return m_seed->text().trimmed().toULongLong(); }
  /// The consent form's file; empty for the built-in form.
  QString consentForm() const { return m_consent->text().trimmed(); }
  /// "simbody" or "kinematic" (Parameters::arm).
  QString arm() const { return m_arm->currentData().toString(); }

  QLineEdit* nameEdit() const { return m_name; }
  QLineEdit* seedEdit() const { return m_seed; }
  QComboBox* armBox() const { return m_arm; }
  QPushButton* okButton() const { return m_buttons->button(QDialogButtonBox::Ok); }
  /// Why OK is disabled; empty when it is not.
  QString whyText() const { return m_why->text(); }

 private:
  void update();

  QLineEdit* m_name;
  QLineEdit* m_seed;
  QLineEdit* m_consent;
  QComboBox* m_arm;
  QLabel* m_why;
  QDialogButtonBox* m_buttons;
};

}  // namespace ui
}  // namespace acrl
