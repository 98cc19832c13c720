#include "ui/review/review_loader.h"

#include <QMetaObject>
#include <QPointer>
#include <QtConcurrent/QtConcurrentRun>

#include "core/analysis/report_files.h"
#include "core/analysis/study_loader.h"
#include "core/analysis/study_statistics.h"

namespace acrl {
namespace ui {
namespace {

// Thrown from the loader's progress callback to stop a cancelled analysis between two runs.
struct Cancelled {};

// Runs `deliver` on the GUI thread, in `loader`'s turn, unless the job was cancelled meanwhile
// or the loader is gone.
template <typename F>
void post(ReviewLoader* loader, const std::shared_ptr<std::atomic<bool>>& cancelled, F deliver) {
  QMetaObject::invokeMethod(
      loader,
      [cancelled, deliver = std::move(deliver)]() mutable {
        if (!*cancelled) deliver();
      },
      Qt::QueuedConnection);
}

}  // namespace

StudyAnalyses analyseStudy(const store::StudyDatabase& db, std::int64_t studyId,
                           const std::function<bool()>& cancelled) {
  StudyAnalyses a;
  a.study = analysis::loadStudy(db, studyId, [&](int, int) {
    if (cancelled && cancelled()) throw Cancelled{};
  });
  a.figures = studyFigures(a.study);
  a.statisticsMarkdown = analysis::summaryMarkdown(a.study, analysis::studyStatistics(a.study), {});
  return a;
}

ReviewLoader::ReviewLoader(QObject* parent) : QObject(parent) { m_pool.setMaxThreadCount(2); }

ReviewLoader::~ReviewLoader() {
  cancel();
  waitForIdle();  // a job holds no pointer to this object, but its connection must close first
}

void ReviewLoader::drop(Job& job) {
  *job.cancelled = true;
  job.cancelled = std::make_shared<std::atomic<bool>>(false);
}

void ReviewLoader::cancel() {
  drop(m_metrics);
  drop(m_analyses);
}

void ReviewLoader::waitForIdle() {
  m_metrics.future.waitForFinished();
  m_analyses.future.waitForFinished();
}

void ReviewLoader::computeMetrics(const std::string& file, std::vector<std::int64_t> runIds,
                                  MetricsCallback done) {
  drop(m_metrics);
  const auto cancelled = m_metrics.cancelled;
  m_metrics.future =
      QtConcurrent::run(&m_pool, [this, file, runIds = std::move(runIds), cancelled, done] {
        try {
          const store::StudyDatabase db(file, store::StudyDatabase::OpenFor::kReading);
          for (const std::int64_t id : runIds) {
            if (*cancelled) return;
            try {
              const std::int64_t steps = db.stepCount(id);
              const std::optional<store::StoredMetrics> m =
                  steps > 0 ? db.computeRunMetrics(id) : std::nullopt;
              post(this, cancelled, [done, id, steps, m] { done(id, steps, m, {}); });
            } catch (const std::exception& e) {  // this run's steps cannot be read: the next
              const QString why = QString::fromStdString(e.what());
              post(this, cancelled, [done, id, why] { done(id, -1, std::nullopt, why); });
            }
          }
        } catch (const std::exception& e) {
          const QString why = QString::fromStdString(e.what());
          for (const std::int64_t id : runIds)
            post(this, cancelled, [done, id, why] { done(id, -1, std::nullopt, why); });
        }
      });
}

void ReviewLoader::analyse(const std::string& file, std::int64_t studyId, AnalysesCallback done) {
  drop(m_analyses);
  const auto cancelled = m_analyses.cancelled;
  m_analyses.future = QtConcurrent::run(&m_pool, [this, file, studyId, cancelled, done] {
    std::shared_ptr<const StudyAnalyses> result;
    QString error;
    try {
      const store::StudyDatabase db(file, store::StudyDatabase::OpenFor::kReading);
      result = std::make_shared<const StudyAnalyses>(
          analyseStudy(db, studyId, [&cancelled] { return cancelled->load(); }));
    } catch (const Cancelled&) {
      return;
    } catch (const std::exception& e) {
      error = QString::fromStdString(e.what());
    }
    post(this, cancelled, [done, result, error] { done(result, error); });
  });
}

}  // namespace ui
}  // namespace acrl
