#pragma once

#include <QDialog>

namespace acrl {
namespace ui {

/// Help > About: what the application is, its version, the versions of the libraries it runs
/// on, and their licences.
class AboutDialog : public QDialog {
  Q_OBJECT

 public:
  explicit AboutDialog(const QString& version, QWidget* parent = nullptr);
};

}  // namespace ui
}  // namespace acrl
