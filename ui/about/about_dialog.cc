#include "ui/about/about_dialog.h"

#include <QDialogButtonBox>
#include <QLabel>
#include <QTextBrowser>
#include <QVBoxLayout>
#include <QtGlobal>

namespace acrl {
namespace ui {

AboutDialog::AboutDialog(const QString& version, QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("About ACRL Studio"));
  auto* layout = new QVBoxLayout(this);
  auto* title = new QLabel(tr("<h2>ACRL Studio %1</h2>"
                              "<p>Interactive reinforcement-learning user studies: an actor-critic "
                              "agent learns to move a simulated Nao robot's left elbow to mirror "
                              "the right, from a participant's EMG control signal and their "
                              "REWARD and PUNISH presses.</p>"
                              "<p>Reproduces Mathewson &amp; Pilarski (2017), <i>Actor-Critic "
                              "Reinforcement Learning with Simultaneous Human Control and "
                              "Feedback</i>.</p>")
                               .arg(version),
                           this);
  title->setWordWrap(true);
  layout->addWidget(title);

  auto* licences = new QTextBrowser(this);
  licences->setOpenExternalLinks(true);
  licences->setHtml(tr("<h3>Built with</h3><ul>"
                       "<li>Qt %1 (Widgets, Bluetooth, SQL): LGPL-3.0</li>"
                       "<li>QCustomPlot: GPL-3.0</li>"
                       "<li>Simbody: Apache-2.0</li>"
                       "<li>Eigen: MPL-2.0</li>"
                       "<li>Mesa OSMesa: MIT</li>"
                       "<li>SQLite: public domain</li>"
                       "</ul>"
                       "<h3>Data</h3>"
                       "<p>The robot model's Nao V5 arm values come from the Nao V5 URDF (the ROS "
                       "nao_description package).</p>"
                       "<p>The test suite ships four recordings from the myo-readings-dataset, "
                       "copyright (c) 2021 Aljaž Frančič, under the MIT licence.</p>")
                        .arg(QString::fromLatin1(qVersion())));
  layout->addWidget(licences, 1);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
  resize(560, 520);
}

}  // namespace ui
}  // namespace acrl
