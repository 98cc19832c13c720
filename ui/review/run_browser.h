#pragma once

#include <QString>
#include <QTimer>
#include <QTreeWidget>
#include <QWidget>
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "core/store/study_database.h"

namespace acrl {
namespace ui {

/// The review's run list: every participant's runs, the simulated ones and the sessions outside
/// a study, with status (and reason), condition, steps, the run list's metrics and the arm.
/// Runs whose metrics (or step count) are not stored show "computing…" until setMetrics() brings
/// them.
///
/// GUI thread only.
class RunBrowser : public QWidget {
  Q_OBJECT

 public:
  explicit RunBrowser(QWidget* parent = nullptr);

  /// Shows `runs` (their stored metrics, where they have them).
  void setRuns(const std::vector<store::RunRow>& runs);
  /// Shows run `runId`'s metrics, or `error` when they cannot be computed: with the others that
  /// arrive within a tenth of a second, so that a burst of them costs one relayout of the list.
  /// `steps` -1: still unknown (the run's steps could not be read).
  void setMetrics(std::int64_t runId, std::int64_t steps,
                  const std::optional<store::StoredMetrics>& metrics, const QString& error = {});
  QTreeWidget* tree() const { return m_tree; }
  /// The run's row, or null.
  QTreeWidgetItem* itemOf(std::int64_t runId) const;

  /// A status in the reviewer's language.
  static QString statusText(store::RunStatus status);
  /// A stored status reason (English, as the application wrote it) in the reviewer's language,
  /// where it is one the application writes; free text (an experimenter's) as it is.
  static QString reasonText(const std::string& reason);

 signals:
  void runChosen(qint64 runId);

 private:
  QTreeWidgetItem* groupFor(const store::RunRow& run, std::map<QString, QTreeWidgetItem*>& groups);
  void showMetrics(QTreeWidgetItem* item, const std::optional<store::StoredMetrics>& metrics,
                   const QString& error);
  void showArrivedMetrics();

  struct Arrived {
    std::int64_t runId;
    std::int64_t steps;
    std::optional<store::StoredMetrics> metrics;
    QString error;
  };
  std::vector<Arrived> m_arrived;  // shown at m_showArrived's next timeout
  QTimer m_showArrived;

  QTreeWidget* m_tree;
  std::map<std::int64_t, QTreeWidgetItem*> m_items;
};

}  // namespace ui
}  // namespace acrl
