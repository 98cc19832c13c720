// acrl-cli report: the paper's figures, tables and tests of a study database or a batch folder.
#include <QApplication>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>

#include <qcustomplot.h>

#include "app/cli/arguments.h"
#include "app/cli/commands.h"
#include "app/cli/progress_bar.h"
#include "app/cli/qt_application.h"
#include "app/cli/subcommand.h"
#include "core/analysis/figure_data.h"
#include "core/analysis/report_files.h"
#include "core/analysis/study_loader.h"
#include "core/analysis/study_statistics.h"
#include "core/io/output_folder.h"
#include "core/io/text_file.h"
#include "core/store/study_database.h"
#include "ui/figures/figure_export.h"
#include "ui/figures/figure_list.h"

namespace acrl::cli {
namespace {

namespace fs = std::filesystem;

const Subcommand& reportSubcommand() {
  static const Subcommand command{
      "report",
      "acrl-cli report (--db STUDY.sqlite [--study NAME] | --batch FOLDER) --out DIR [--force]",
      "Analyses a study (its complete C, C+F, F sessions and simulated runs) or a batch folder\n"
      "and writes into DIR the paper's six figures and the feedback-MAE scatter as PNG and\n"
      "PDF, conditions_summary.csv (median and IQR per condition and measure),\n"
      "statistics.csv (MAE, EMG error: Friedman across C, C+F, F, pairwise Wilcoxon with\n"
      "Holm; feedback, rewards, punishments: Wilcoxon C+F vs F; Spearman of feedback and\n"
      "MAE), per_run.csv and summary.md. Needs no display.\n"
      "DIR is replaced whole or not at all: the files are written into .DIR.partial-PID\n"
      "beside it and swapped in once complete, with a manifest (.acrl-manifest) of the\n"
      "files written; with --force, the files of DIR that acrl-cli did not write are kept.\n"
      "Exit codes: 0 done, 1 unreadable input or a file that cannot be written (DIR is\n"
      "then as it was), 2 usage error.",
      {
          "--db FILE: study database to analyse (never created)",
          "--study NAME: the study to analyse; needed when the database holds several",
          "--batch FOLDER: an acrl-cli batch output folder to analyse instead",
          "--out DIR: output folder; must not exist unless --force",
          "--force: replace an existing output folder (keeping files report did not write)",
      },
      ""};
  return command;
}

struct ReportOptions {
  std::string db;
  std::string study;
  std::string batch;
  fs::path out;
  bool force = false;
};

ReportOptions parseReportOptions(const Arguments& a) {
  ReportOptions o;
  o.db = a.value("db");
  o.study = a.value("study");
  o.batch = a.value("batch");
  o.out = a.value("out");
  o.force = a.has("force");
  if (o.db.empty() == o.batch.empty()) throw UsageError("give either --db or --batch");
  if (a.has("study") && o.db.empty()) throw UsageError("--study needs --db");
  if (o.out.empty()) throw UsageError("--out is required and must name a folder");
  std::error_code ec;
  if (fs::exists(o.out, ec) && !o.force)
    throw UsageError(o.out.string() + " already exists; pass --force to write into it");
  return o;
}

std::int64_t selectStudy(const store::StudyDatabase& db, const std::string& name) {
  const std::vector<store::StudyRow> studies = db.studies();
  if (studies.empty()) throw analysis::AnalysisError(db.path() + ": holds no study");
  if (name.empty() && studies.size() == 1) return studies.front().id;
  std::string names;
  for (const store::StudyRow& s : studies) {
    if (s.name == name) return s.id;
    names += (names.empty() ? "\"" : ", \"") + s.name + "\"";
  }
  if (name.empty())
    throw UsageError(db.path() + " holds several studies; choose one with --study: " + names);
  throw UsageError(db.path() + " has no study \"" + name + "\"; it has " + names);
}

analysis::StudyData loadData(const ReportOptions& o, const analysis::LoadProgress& progress) {
  if (o.db.empty()) return analysis::loadBatchFolder(o.batch, progress);
  try {
    // read-only: never creates, migrates or writes the file; a read-only medium will do
    const store::StudyDatabase db(o.db, store::StudyDatabase::OpenFor::kReading);
    return analysis::loadStudy(db, selectStudy(db, o.study), progress);
  } catch (const store::StoreError& e) {
    throw analysis::AnalysisError(e.what());
  }
}

int writeReport(const ReportOptions& o, SubcommandRun& run) {
  // QCustomPlot is a widget; the offscreen platform needs no display
  const auto app = makeQtApplication<QApplication>(true);
  run.keepsOutput(o.out);
  ProgressBar& bar = run.startProgress("report");
  const int kSteps = static_cast<int>(ui::kStudyFigureCount) + 1;  // the figures, the tables
  int runs = 0;
  const analysis::StudyData data = loadData(o, [&](int done, int total) {
    runs = total;
    bar.update(done, total + kSteps);
  });
  const std::vector<ui::StudyFigure> figures = ui::studyFigures(data);
  OutputFolder out(o.out, o.force, "acrl-cli report");  // swapped in once every file is written

  std::vector<analysis::FigureFile> files;
  QCustomPlot plot;
  plot.resize(ui::kFigureWidth, ui::kFigureHeight);
  int done = runs;
  for (const ui::StudyFigure& f : figures) {
    f.draw(plot);
    const std::string png = std::string(f.stem) + ".png", pdf = std::string(f.stem) + ".pdf";
    ui::savePng(plot, out.dir() / png);
    ui::savePdf(plot, out.dir() / pdf);
    files.push_back({f.title, {png, pdf}});
    bar.update(++done, runs + kSteps);
  }
  const auto statistics = analysis::studyStatistics(data);
  out.writeFile("conditions_summary.csv", analysis::conditionsSummaryCsv(statistics));
  out.writeFile("statistics.csv", analysis::statisticsCsv(statistics));
  out.writeFile("per_run.csv", analysis::perRunCsv(data));
  out.writeFile("summary.md", analysis::summaryMarkdown(data, statistics, files));
  out.commit();
  bar.update(++done, runs + kSteps);
  bar.finish();
  for (const std::string& note : out.leftovers())
    std::fprintf(stderr, "acrl-cli report: %s\n", note.c_str());
  const auto diverged =
      std::count_if(data.excluded.begin(), data.excluded.end(),
                    [](const analysis::ExcludedRun& e) { return e.status == "diverged"; });
  std::fprintf(stderr, "acrl-cli report: %zu runs analysed, %zu excluded%s -> %s\n%s\n",
               data.runs.size(), data.excluded.size(),
               diverged ? (" (" + std::to_string(diverged) + " diverged)").c_str() : "",
               o.out.string().c_str(), analysis::armsLine(data).c_str());
  return kExitOk;
}

}  // namespace

std::vector<Subcommand> reportSubcommands() { return {reportSubcommand()}; }

int reportCommand(const std::vector<std::string>& args) {
  return runSubcommand(args, reportSubcommand(), parseReportOptions, writeReport);
}

}  // namespace acrl::cli
