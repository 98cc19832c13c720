#include "ui/study/study_runner.h"

#include <QDialog>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressDialog>
#include <QRandomGenerator>
#include <QSpinBox>
#include <QVBoxLayout>
#include <QtConcurrent>
#include <atomic>

#include "core/store/run_results.h"
#include "core/study/parameters.h"
#include "core/study/randomizer.h"
#include "core/study/run.h"
#include "ui/emg_source/emg_source_panel.h"
#include "ui/main_window/main_window.h"
#include "ui/study/consent_dialog.h"

namespace acrl {
namespace ui {
namespace {

QString qs(const std::string& s) { return QString::fromStdString(s); }

QLabel* heading(const QString& text, QWidget* parent) {
  auto* label = new QLabel(text, parent);
  label->setStyleSheet("font-size: 16pt; font-weight: bold;");
  return label;
}

QLabel* paragraph(const QString& text, QWidget* parent) {
  auto* label = new QLabel(text, parent);
  label->setWordWrap(true);
  return label;
}

}  // namespace

StudyRunner::StudyRunner(MainWindow& window, store::ConsentStore& consent, const QString& language,
                         QWidget* parent)
    : QWidget(parent, Qt::Window),
      m_window(window),
      m_db(window.database()),
      m_consent(consent),
      m_language(language),
      m_pages(new QStackedWidget(this)) {
  setWindowTitle(tr("Study runner"));
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(m_pages);
  buildPages();
  connect(&m_window.controller(), &SessionController::stateChanged, this,
          &StudyRunner::sessionEnded);
  refreshStudies();
  resize(620, 520);
}

void StudyRunner::buildPages() {
  // 1. the study
  auto* study = new QWidget(this);
  auto* sl = new QVBoxLayout(study);
  sl->addWidget(heading(tr("1. Study"), study));
  sl->addWidget(paragraph(
      tr("Choose the study, or create one. Its parameters are those of the main window, and "
         "are locked once the first participant starts."),
      study));
  m_studies = new QComboBox(study);
  sl->addWidget(m_studies);
  auto* studyButtons = new QHBoxLayout;
  auto* create = new QPushButton(tr("New study…"), study);
  auto* simulated = new QPushButton(tr("Run simulated conditions…"), study);
  auto* next1 = new QPushButton(tr("Next"), study);
  studyButtons->addWidget(create);
  studyButtons->addWidget(simulated);
  studyButtons->addStretch();
  studyButtons->addWidget(next1);
  sl->addStretch();
  sl->addLayout(studyButtons);
  connect(create, &QPushButton::clicked, this, [this] {
    QDialog dialog(this);
    dialog.setWindowTitle(tr("New study"));
    auto* form = new QFormLayout(&dialog);
    auto* name = new QLineEdit(&dialog);
    auto* seed =
        new QLineEdit(QString::number(QRandomGenerator::global()->bounded(1, 1000000)), &dialog);
    auto* consentFile = new QLineEdit(&dialog);
    consentFile->setPlaceholderText(tr("built-in form"));
    auto* browse = new QPushButton(tr("Browse…"), &dialog);
    connect(browse, &QPushButton::clicked, &dialog, [&] {
      const QString f = QFileDialog::getOpenFileName(&dialog, tr("Consent form"), {},
                                                     tr("Markdown (*.md);;All files (*)"));
      if (!f.isEmpty()) consentFile->setText(f);
    });
    form->addRow(tr("Name:"), name);
    form->addRow(tr("Study seed:"), seed);
    auto* fileRow = new QHBoxLayout;
    fileRow->addWidget(consentFile);
    fileRow->addWidget(browse);
    form->addRow(tr("Consent form:"), fileRow);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    if (dialog.exec() != QDialog::Accepted || name->text().trimmed().isEmpty()) return;
    try {
      const std::int64_t id =
          createStudy(name->text().trimmed(), seed->text().toULongLong(), consentFile->text());
      m_studies->setCurrentIndex(m_studies->findData(QVariant::fromValue<qlonglong>(id)));
    } catch (const std::exception& e) {
      QMessageBox::warning(this, tr("New study"), qs(e.what()));
    }
  });
  connect(simulated, &QPushButton::clicked, this, [this] {
    if (m_studies->currentIndex() < 0) return;
    m_studyId = m_studies->currentData().toLongLong();
    bool ok = false;
    const int seeds =
        QInputDialog::getInt(this, tr("Simulated conditions"),
                             tr("Runs of sim(C+F) and of sim(C):"), 30, 1, 1000, 1, &ok);
    if (ok) runSimulated(seeds);
  });
  connect(next1, &QPushButton::clicked, this, [this] {
    if (m_studies->currentIndex() >= 0) chooseStudy(m_studies->currentData().toLongLong());
  });
  m_pages->addWidget(study);

  // 2. the participant
  auto* participant = new QWidget(this);
  auto* pl = new QVBoxLayout(participant);
  pl->addWidget(heading(tr("2. Participant"), participant));
  pl->addWidget(paragraph(
      tr("Enrol a new participant, or choose one to resume at their next unfinished condition. "
         "Participants are known by a generated code only."),
      participant));
  m_participants = new QListWidget(participant);
  pl->addWidget(m_participants, 1);
  m_participantLabel = paragraph({}, participant);
  pl->addWidget(m_participantLabel);
  auto* pb = new QHBoxLayout;
  auto* enrolButton = new QPushButton(tr("Enrol new participant…"), participant);
  auto* withdrawButton = new QPushButton(tr("Withdraw…"), participant);
  auto* next2 = new QPushButton(tr("Next"), participant);
  pb->addWidget(enrolButton);
  pb->addWidget(withdrawButton);
  pb->addStretch();
  pb->addWidget(next2);
  pl->addLayout(pb);
  connect(enrolButton, &QPushButton::clicked, this, [this] {
    bool ok = false;
    const QString note = QInputDialog::getText(
        this, tr("Enrol participant"),
        tr("Optional note for the experimenter (for example the session slot).\n"
           "Never write a name, initials or anything that identifies the person."),
        QLineEdit::Normal, {}, &ok);
    if (ok) attempt([&] { enrol(note); });
  });
  connect(withdrawButton, &QPushButton::clicked, this, [this] { withdraw(); });
  connect(m_participants, &QListWidget::currentRowChanged, this, [this](int row) {
    if (row >= 0) chooseParticipant(m_participants->item(row)->data(Qt::UserRole).toLongLong());
  });
  connect(next2, &QPushButton::clicked, this, [this] {
    if (m_participant) goTo(kConsent);
  });
  m_pages->addWidget(participant);

  // 3. consent
  auto* consentPage = new QWidget(this);
  auto* cl = new QVBoxLayout(consentPage);
  cl->addWidget(heading(tr("3. Consent"), consentPage));
  m_consentLabel = paragraph({}, consentPage);
  cl->addWidget(m_consentLabel);
  cl->addStretch();
  auto* cb = new QHBoxLayout;
  auto* take = new QPushButton(tr("Show the consent form…"), consentPage);
  m_consentNext = new QPushButton(tr("Next"), consentPage);
  cb->addWidget(take);
  cb->addStretch();
  cb->addWidget(m_consentNext);
  cl->addLayout(cb);
  connect(take, &QPushButton::clicked, this, &StudyRunner::takeConsent);
  connect(m_consentNext, &QPushButton::clicked, this, [this] { goTo(kEmg); });
  m_pages->addWidget(consentPage);

  // 4. the EMG source
  auto* emg = new QWidget(this);
  auto* el = new QVBoxLayout(emg);
  el->addWidget(heading(tr("4. Armband"), emg));
  el->addWidget(paragraph(
      tr("For C and C+F the participant controls the robot with the Myo: in the main window's "
         "EMG source panel, scan, connect, and calibrate (5 s relaxed, then 5 s flexed). "
         "Condition F uses simulated EMG and needs no armband."),
      emg));
  m_emgLabel = paragraph({}, emg);
  el->addWidget(m_emgLabel);
  el->addStretch();
  auto* next4 = new QPushButton(tr("Next"), emg);
  el->addWidget(next4, 0, Qt::AlignRight);
  connect(next4, &QPushButton::clicked, this, [this] { goTo(kPractice); });
  m_pages->addWidget(emg);

  // 5. practice
  auto* practice = new QWidget(this);
  auto* prl = new QVBoxLayout(practice);
  prl->addWidget(heading(tr("5. Practice (optional)"), practice));
  prl->addWidget(paragraph(
      tr("A two-minute C+F session to get used to the armband and the buttons. It is stored "
         "as a practice run and left out of the analyses."),
      practice));
  prl->addStretch();
  auto* prb = new QHBoxLayout;
  auto* runPractice = new QPushButton(tr("Run practice"), practice);
  auto* skip = new QPushButton(tr("Skip"), practice);
  prb->addWidget(runPractice);
  prb->addStretch();
  prb->addWidget(skip);
  prl->addLayout(prb);
  connect(runPractice, &QPushButton::clicked, this, [this] {
    SessionSetup setup;
    setup.params = Parameters::fromJson(parseJson(m_db.study(m_studyId).parametersJson));
    setup.params.steps = 4000;  // two minutes at 30 ms
    setup.condition = findCondition("CF");
    setup.seed = 1;
    setup.kind = "practice";
    setup.studyId = m_studyId;
    setup.participantId = m_participant ? m_participant->id : 0;
    showParticipantScreen(tr("Practice"), instructions("CF"));
    m_window.launch(std::move(setup));
  });
  connect(skip, &QPushButton::clicked, this, [this] { goTo(kConditions); });
  m_pages->addWidget(practice);

  // 6. the conditions
  auto* conditions = new QWidget(this);
  auto* col = new QVBoxLayout(conditions);
  col->addWidget(heading(tr("6. Conditions"), conditions));
  m_conditionsLabel = paragraph({}, conditions);
  m_conditionsLabel->setStyleSheet("font-size: 12pt;");
  col->addWidget(m_conditionsLabel);
  col->addStretch();
  auto* cob = new QHBoxLayout;
  auto* instruct = new QPushButton(tr("Show instructions"), conditions);
  m_startCondition = new QPushButton(tr("Start condition"), conditions);
  cob->addWidget(instruct);
  cob->addStretch();
  cob->addWidget(m_startCondition);
  col->addLayout(cob);
  connect(instruct, &QPushButton::clicked, this, [this] {
    const int position = m_participant ? m_db.nextPosition(m_participant->id) : -1;
    if (position < 0) return;
    const std::string code =
        conditionOrders()[static_cast<std::size_t>(m_participant->conditionOrder)]
                         [static_cast<std::size_t>(position)];
    showParticipantScreen(tr("Part %1 of 3").arg(position + 1), instructions(code));
  });
  connect(m_startCondition, &QPushButton::clicked, this, [this] { startNextCondition(); });
  m_pages->addWidget(conditions);

  // 7. comments
  auto* comments = new QWidget(this);
  auto* cml = new QVBoxLayout(comments);
  cml->addWidget(heading(tr("7. Comments"), comments));
  cml->addWidget(
      paragraph(tr("The participant's comments on the study, in their own words (optional). Do not "
                   "write names."),
                comments));
  m_comments = new QPlainTextEdit(comments);
  cml->addWidget(m_comments, 1);
  auto* save = new QPushButton(tr("Save and finish"), comments);
  cml->addWidget(save, 0, Qt::AlignRight);
  connect(save, &QPushButton::clicked, this, [this] {
    if (!m_participant) return;
    const bool saved = attempt([this] {
      m_db.setParticipantComments(m_participant->id,
                                  m_comments->toPlainText().trimmed().toStdString());
      m_db.setParticipantStatus(m_participant->id, "complete");
    });
    if (saved) goTo(kDone);
  });
  m_pages->addWidget(comments);

  // 8. done
  auto* done = new QWidget(this);
  auto* dl = new QVBoxLayout(done);
  dl->addWidget(heading(tr("8. Done"), done));
  dl->addWidget(
      paragraph(tr("Thank the participant. Their data is saved under their code."), done));
  dl->addStretch();
  auto* another = new QPushButton(tr("Next participant"), done);
  dl->addWidget(another, 0, Qt::AlignRight);
  connect(another, &QPushButton::clicked, this, [this] {
    m_participant.reset();
    goTo(kParticipant);
  });
  m_pages->addWidget(done);
}

bool StudyRunner::attempt(const std::function<void()>& action) {
  try {
    action();
    return true;
  } catch (const std::exception& e) {  // a full disk, a locked or damaged file: say so, keep going
    QMessageBox::warning(this, tr("Study database"), qs(e.what()));
    return false;
  }
}

void StudyRunner::refreshStudies() {
  m_studies->clear();
  for (const store::StudyRow& s : m_db.studies())
    m_studies->addItem(
        tr("%1 (seed %2, parameters v%3)").arg(qs(s.name)).arg(s.seed).arg(s.parametersVersion),
        QVariant::fromValue<qlonglong>(s.id));
}

std::int64_t StudyRunner::createStudy(const QString& name, quint64 seed,
                                      const QString& consentForm) {
  const std::string form =
      consentForm.isEmpty() ? std::string("builtin") : consentForm.toStdString();
  if (form != "builtin") store::ConsentForm::load(form);  // refuse an unreadable form now
  const std::int64_t id =
      m_db.createStudy(name.toStdString(), seed, m_window.parameters().toJson().dump(), form);
  refreshStudies();
  return id;
}

void StudyRunner::chooseStudy(std::int64_t studyId) {
  m_studyId = studyId;
  const store::StudyRow study = m_db.study(studyId);
  const std::string source = study.consentForm == "builtin"
                                 ? store::defaultConsentFormSource(m_language.toStdString())
                                 : study.consentForm;
  try {
    m_form = store::ConsentForm::load(source);
  } catch (const std::exception& e) {
    m_form.reset();
    QMessageBox::warning(this, tr("Consent form"), qs(e.what()));
  }
  refreshParticipant();
  goTo(kParticipant);
}

void StudyRunner::enrol(const QString& note) {
  const store::ParticipantRow p = m_db.enrolParticipant(m_studyId, note.trimmed().toStdString());
  m_participant = p;
  refreshParticipant();
}

void StudyRunner::chooseParticipant(std::int64_t participantId) {
  if (m_participant && m_participant->id == participantId) return;
  m_participant = m_db.participant(participantId);
  refreshParticipant();
}

void StudyRunner::refreshParticipant() {
  const QSignalBlocker block(m_participants);
  m_participants->clear();
  for (const store::ParticipantRow& p : m_db.participants(m_studyId)) {
    const int next = p.status == "withdrawn" ? -1 : m_db.nextPosition(p.id);
    auto* item = new QListWidgetItem(
        tr("%1   order %2   %3%4")
            .arg(qs(p.code), qs(conditionOrderText(p.conditionOrder)), qs(p.status),
                 next >= 0 ? tr(", next: part %1").arg(next + 1) : QString()),
        m_participants);
    item->setData(Qt::UserRole, QVariant::fromValue<qlonglong>(p.id));
    if (m_participant && m_participant->id == p.id) m_participants->setCurrentItem(item);
  }
  m_participantLabel->setText(
      m_participant
          ? tr("Selected: %1, order %2.")
                .arg(qs(m_participant->code), qs(conditionOrderText(m_participant->conditionOrder)))
          : tr("No participant selected."));
}

bool StudyRunner::hasValidConsent() const {
  return m_participant && m_form &&
         m_consent.validConsent(m_participant->code, m_form->version).has_value();
}

void StudyRunner::takeConsent() {
  if (!m_participant || !m_form) return;
  ConsentDialog dialog(*m_form, qs(m_participant->code), this);
  if (dialog.exec() == QDialog::Accepted) recordConsent(dialog.record());
}

bool StudyRunner::recordConsent(const store::ConsentRecord& record) {
  try {
    m_consent.record(record);
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Consent"), qs(e.what()));
    return false;
  }
  goTo(kConsent);
  return true;
}

void StudyRunner::goTo(Page page) {
  if (page == kConsent) {
    const bool valid = hasValidConsent();
    m_consentLabel->setText(
        valid ? tr("Consent recorded for %1 (form version %2).")
                    .arg(qs(m_participant->code), qs(m_form->version))
              : tr("No consent yet for the current form. Show the form to the participant; "
                   "no run can start without it."));
    m_consentNext->setEnabled(valid);
  }
  if (page == kEmg && m_window.emgPanel()) m_emgLabel->setText(m_window.emgPanel()->healthText());
  if (page >= kEmg && page <= kConditions && !hasValidConsent())
    page = kConsent;  // the consent gate
  if (page == kConditions) refreshConditions();
  m_pages->setCurrentIndex(page);
}

QString StudyRunner::instructions(const std::string& condition) const {
  if (condition == "C")
    return tr(
        "Move the robot's left arm with your wrist. When the robot's right arm goes up, flex your "
        "wrist; when it goes down, relax. The robot learns to follow you. The buttons are off in "
        "this part.");
  if (condition == "CF")
    return tr(
        "Move the robot's left arm with your wrist, as before, and tell it how it is doing: press "
        "REWARD when it does well and PUNISH when it does badly.");
  return tr(
      "This time the robot gets its signal by itself: keep your wrist relaxed. Watch the robot and "
      "teach it with the buttons: REWARD when it does well, PUNISH when it does badly.");
}

void StudyRunner::showParticipantScreen(const QString& title, const QString& text) {
  m_window.showParticipantWindow();
  if (m_window.participantWindow()) m_window.participantWindow()->showMessage(title, text);
}

void StudyRunner::refreshConditions() {
  if (!m_participant) return;
  const int next = m_db.nextPosition(m_participant->id);
  QString text =
      tr("Selected: %1, order %2.")
          .arg(qs(m_participant->code), qs(conditionOrderText(m_participant->conditionOrder))) +
      "\n\n";
  for (int position = 0; position < 3; ++position) {
    const std::string code =
        conditionOrders()[static_cast<std::size_t>(m_participant->conditionOrder)]
                         [static_cast<std::size_t>(position)];
    const QString state = position < next || next < 0
                              ? tr("complete")
                              : (position == next ? tr("next") : tr("to do"));
    const std::string_view label = findCondition(code)->label;
    text += tr("Part %1: %2 (%3)")
                .arg(position + 1)
                .arg(QString::fromUtf8(label.data(), int(label.size())), state) +
            "\n";
  }
  m_conditionsLabel->setText(text);
  m_startCondition->setEnabled(next >= 0 && !m_waitingForRun);
  m_startCondition->setText(next >= 0 ? tr("Start part %1").arg(next + 1) : tr("All parts done"));
  if (next < 0 && !m_waitingForRun) goTo(kComments);
}

bool StudyRunner::startNextCondition() {
  if (!m_participant || !hasValidConsent()) return false;  // no consent, no run
  const int position = m_db.nextPosition(m_participant->id);
  if (position < 0) return false;
  // the planned run fixes the condition and the seed; parameters are the study's current ones
  store::RunRow planned;
  for (const store::RunRow& r : m_db.participantRuns(m_participant->id))
    if (r.info.orderPosition == position) planned = r;
  SessionSetup setup;
  setup.params = Parameters::fromJson(parseJson(m_db.study(m_studyId).parametersJson));
  setup.condition = findCondition(planned.info.condition);
  setup.seed = planned.info.seed;
  setup.participantId = m_participant->id;
  setup.orderPosition = position;
  if (m_window.participantWindow()) m_window.participantWindow()->showRobot();
  if (!m_window.launch(std::move(setup))) return false;
  m_waitingForRun = true;
  m_runningPosition = position;
  refreshConditions();
  return true;
}

void StudyRunner::sessionEnded(SessionState state) {
  if (state != SessionState::kFinished && state != SessionState::kStopped &&
      state != SessionState::kFailed)
    return;
  if (!m_waitingForRun) return;
  m_waitingForRun = false;
  if (state == SessionState::kFinished)
    showParticipantScreen(tr("Well done!"),
                          tr("This part is over. Take a short break; the experimenter will start "
                             "the next part when you are ready."));
  refreshParticipant();
  refreshConditions();
}

bool StudyRunner::withdraw(bool confirmed) {
  if (!m_participant) return false;
  const QString code = qs(m_participant->code);
  if (!confirmed) {
    if (QMessageBox::warning(
            this, tr("Withdraw participant"),
            tr("Withdraw %1? All of their runs, steps, presses and EMG will be deleted from the "
               "study database. Their consent record is kept with the date of withdrawal.")
                .arg(code),
            QMessageBox::Yes | QMessageBox::No, QMessageBox::No) != QMessageBox::Yes)
      return false;
    bool ok = false;
    const QString typed =
        QInputDialog::getText(this, tr("Withdraw participant"),
                              tr("This cannot be undone. Type the code %1 to confirm:").arg(code),
                              QLineEdit::Normal, {}, &ok);
    if (!ok || typed.trimmed() != code) return false;
  }
  const std::int64_t id = m_participant->id;
  const std::string participantCode = m_participant->code;
  if (!attempt([&] {
        m_db.withdrawParticipant(id);
        m_consent.markWithdrawn(participantCode);
      }))
    return false;
  m_participant.reset();
  refreshParticipant();
  return true;
}

int StudyRunner::runSimulated(int seeds) {
  const store::StudyRow study = m_db.study(m_studyId);
  const Parameters params = Parameters::fromJson(parseJson(study.parametersJson));
  const std::string path = m_db.path();
  QProgressDialog progress(tr("Running sim(C+F) and sim(C)…"), tr("Cancel"), 0, 2 * seeds, this);
  progress.setWindowModality(Qt::WindowModal);
  progress.setMinimumDuration(0);
  std::atomic<int> done{0};
  std::atomic<bool> cancel{false};
  // the runs are computed and stored on a worker thread, with its own database connection
  std::string error;
  QFuture<int> future = QtConcurrent::run([&, seeds] {
    int stored = 0;
    try {
      store::StudyDatabase db(path);
      for (const char* code : {"simCF", "simC"}) {
        for (int k = 0; k < seeds && !cancel; ++k) {
          const std::uint64_t seed = study.seed * 1000 + static_cast<std::uint64_t>(k) + 1;
          const RunResult result = simulateRun(params, *findCondition(code), seed);
          store::storeSimulatedRun(db, study, code, seed, result,
                                   QCoreApplication::applicationVersion().toStdString());
          ++stored;
          ++done;
        }
      }
    } catch (const std::exception& e) {
      error = e.what();
    }
    return stored;
  });
  while (!future.isFinished()) {
    progress.setValue(done);
    QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
    if (progress.wasCanceled()) cancel = true;
    QThread::msleep(20);
  }
  progress.setValue(2 * seeds);
  const int stored = future.result();
  if (!error.empty())
    QMessageBox::warning(this, tr("Simulated conditions"),
                         tr("Stopped after %1 runs: %2").arg(stored).arg(qs(error)));
  return stored;
}

}  // namespace ui
}  // namespace acrl
