#include "gui/main_window.h"

#include <algorithm>
#include <sstream>

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPushButton>
#include <QScreen>
#include <QSettings>
#include <QSplitter>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabWidget>
#include <QTimer>
#include <QUndoStack>
#include <QVBoxLayout>

#include "budget/budget_panel.h"
#include "common/column_scroll_area.h"
#include "common/gui_timing.h"
#include "common/param_labels.h"
#include "common/wheel_guard.h"
#include "compensim/errors.h"
#include "compensim/file_io.h"
#include "compensim/limits.h"
#include "compensim/presets.h"
#include "compensim/result_io.h"
#include "compensim/sweep.h"
#include "gui/translations.h"
#include "gui/user_guide.h"
#include "gui/window_geometry.h"
#include "optimize/optimize_panel.h"
#include "plots_qwt/plot_panel.h"
#include "results/result_model.h"
#include "results/results_panel.h"
#include "run/run_bar.h"
#include "run/run_controller.h"
#include "run/run_panels.h"
#include "scenario/input_messages.h"
#include "scenario/scenario_history.h"
#include "scenario/scenario_model.h"
#include "scenario/scenario_panels.h"
#include "view3d/surface_panel.h"

namespace compensim::gui {
namespace {

constexpr int kMaxRecentFiles = 8;

/// The action's untranslated text is kept on the action itself, for retranslate().
constexpr const char* kSourceText = "compensimSourceText";

QAction* add_action(QMenu* menu, const char* text, const QKeySequence& shortcut = {}) {
  QAction* action = menu->addAction(QString());
  if (!shortcut.isEmpty()) action->setShortcut(shortcut);
  action->setProperty(kSourceText, QByteArray(text));
  return action;
}

}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      model_(new widgets::ScenarioModel(this)),
      history_(new widgets::ScenarioHistory(model_, this)),
      controller_(new widgets::RunController(this)),
      result_model_(new widgets::ResultModel(this)),
      monte_carlo_(new widgets::MonteCarloPanel(model_)),
      sweep_panel_(new widgets::SweepPanel),
      plot_(new widgets::PlotPanel(result_model_)),
      surface_(new widgets::SurfacePanel(result_model_)),
      results_(new widgets::ResultsPanel(result_model_)),
      run_bar_(new widgets::RunBar),
      tabs_(new QTabWidget) {
  widgets::WheelGuard::install(QCoreApplication::instance());  // before any field is polished
  auto* splitter = new QSplitter;
  splitter->addWidget(buildScenarioColumn());
  splitter->addWidget(buildResultsSide());
  splitter->setStretchFactor(1, 1);
  setCentralWidget(splitter);
  statusBar();  // made now, not with the first message, which would shrink the window's content
  setAcceptDrops(true);
  buildMenus();
  buildEditMenu();
  addOptimizeDock();
  connectPanels();
  connectController();
  restoreWindowGeometry();
  loadPreset(QStringLiteral("small-object-paper"));
  retranslate();
  session_ready_ = true;
}

QWidget* MainWindow::buildScenarioColumn() {
  // The scenario, one panel per feature, scrolling as one column.
  auto* form = new QWidget;
  auto* column = new QVBoxLayout(form);
  column->addWidget(widgets::makeObjectPanel(model_));
  column->addWidget(widgets::makeTruthPanel(model_));
  column->addWidget(widgets::makeErrorsPanel(model_));
  for (auto* panel : widgets::makePlanPanels(model_)) column->addWidget(panel);
  column->addWidget(monte_carlo_);
  column->addStretch(1);
  scenario_column_ = new widgets::ColumnScrollArea(form);
  return scenario_column_;
}

QWidget* MainWindow::buildResultsSide() {
  // The results, over the sweep set-up and the run bar.
  tabs_->addTab(plot_, QString());
  tabs_->addTab(surface_, QString());
  tabs_->addTab(results_, QString());
  budget_ = new widgets::BudgetPanel(model_, monte_carlo_);
  tabs_->addTab(budget_, QString());
  auto* right = new QWidget;
  auto* right_column = new QVBoxLayout(right);
  right_column->setContentsMargins(0, 0, 0, 0);
  right_column->addWidget(tabs_, 1);
  // The sweep's set-up beside the buttons that start it (docs/gui.md, "Layout").
  right_column->addWidget(sweep_panel_);
  right_column->addWidget(run_bar_);
  return right;
}

void MainWindow::addOptimizeDock() {
  // The best-plan search (docs/plan-search.md §1), a dock of its own; a plan it puts in is undoable.
  // It sits on the right, closed at first, so that the plot keeps the window's height; Tools →
  // Best plan opens and closes it.
  auto* optimize = new widgets::OptimizePanel(model_, history_, this);
  addDockWidget(Qt::RightDockWidgetArea, optimize);
  optimize->hide();
  tools_menu_ = new QMenu(this);
  menuBar()->insertMenu(language_menu_->menuAction(), tools_menu_);
  QAction* show_optimize = optimize->toggleViewAction();
  // Its text is the dock's (translated) title, which Qt keeps it in step with.
  show_optimize->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_B));
  tools_menu_->addAction(show_optimize);
  connect(show_optimize, &QAction::triggered, this, [this] { rememberWantedSize(); });
  connect(optimize, &QDockWidget::visibilityChanged, this, [this] {
    // Once the dock's layout request has run, which may have grown the window.
    QTimer::singleShot(0, this, &MainWindow::keepOnScreen);
  });
}

void MainWindow::rememberWantedSize() {
  if (!settled_size_.isValid() || size() != settled_size_) wanted_size_ = size();
}

void MainWindow::keepOnScreen() {
  if (!wanted_size_.isValid()) rememberWantedSize();
  const int max_width = std::max(maxFrameWidth(this), wanted_size_.width());
  for (QDockWidget* dock : findChildren<QDockWidget*>()) fitDockToContent(dock, max_width);
  settleOnScreen(this, wanted_size_);
  settled_size_ = size();
}

void MainWindow::connectPanels() {
  connect(surface_, &widgets::SurfacePanel::saved, this, [this](const QString& path) {
    statusBar()->showMessage(tr("3-D view saved to %1").arg(QDir::toNativeSeparators(path)),
                             widgets::kConfirmationTimeout_ms);
  });
  connect(plot_, &widgets::PlotPanel::saved, this, [this](const QString& path) {
    statusBar()->showMessage(tr("Plot exported to %1").arg(QDir::toNativeSeparators(path)),
                             widgets::kConfirmationTimeout_ms);
  });
  connect(plot_, &widgets::PlotPanel::copied, this, [this] {
    statusBar()->showMessage(tr("Plot copied to the clipboard as an image"),
                             widgets::kConfirmationTimeout_ms);
  });
  connect(model_, &widgets::ScenarioModel::scenarioChanged, this, &MainWindow::updateAllowed);
  connect(model_, &widgets::ScenarioModel::fieldErrorChanged, this, &MainWindow::updateAllowed);
  connect(model_, &widgets::ScenarioModel::modifiedChanged, this, &MainWindow::updateTitle);
  connect(model_, &widgets::ScenarioModel::scenarioReplaced, this,
          &MainWindow::updateTitle);  // New drops the file name
  connect(model_, &widgets::ScenarioModel::scenarioChanged, this,
          [this] { result_model_->scenarioEdited(model_->scenario()); });
  connect(monte_carlo_, &widgets::MonteCarloPanel::estimatorsChanged, this, &MainWindow::updateAllowed);
  connect(sweep_panel_, &widgets::SweepPanel::changed, this, &MainWindow::updateAllowed);
  // docs/gui.md, "Files": the Sweep panel's set-up is the document's sweep (docs/scenario.md,
  // "The sweep set-up"). An edit of it is an undoable edit of the document; a document opened
  // with one shows it, and one without takes the panel's as it is.
  connect(sweep_panel_, &widgets::SweepPanel::changed, this, [this] {
    if (const auto stored = sweep_panel_->stored()) model_->setSweep(*stored, true);
  });
  connect(model_, &widgets::ScenarioModel::scenarioReplaced, this, [this] {
    if (model_->scenario().sweep.given)
      sweep_panel_->setStored(model_->scenario().sweep);
    else if (const auto stored = sweep_panel_->stored())
      model_->setSweep(*stored, false);
  });
  connect(model_, &widgets::ScenarioModel::sweepChanged, this, &MainWindow::updateAllowed);
  connect(results_, &widgets::ResultsPanel::tableCopied, this, [this](int rows) {
    // "rows: N" rather than "N rows": no plural forms to get wrong in Ukrainian and Russian.
    statusBar()->showMessage(tr("Table copied to the clipboard, tab-separated (rows: %1)").arg(rows),
                             widgets::kConfirmationTimeout_ms);
  });
  connect(run_bar_, &widgets::RunBar::runRequested, this, &MainWindow::startRun);
  connect(run_bar_, &widgets::RunBar::sweepRequested, this, &MainWindow::startSweep);
  connect(run_bar_, &widgets::RunBar::cancelRequested, controller_, &widgets::RunController::cancel);
}

void MainWindow::connectController() {
  connect(controller_, &widgets::RunController::started, this, [this] {
    result_model_->computationStarted(model_->scenario());
    run_bar_->setBusy(true);
    showStatus({});  // the last computation's "finished" is not this one's
  });
  connect(controller_, &widgets::RunController::progress, run_bar_, &widgets::RunBar::showProgress);
  connect(controller_, &widgets::RunController::runFinished, this, [this](const StudyResult& r) {
    result_model_->setRun(r);
    tabs_->setCurrentWidget(results_);
    showEnded(r.cancelled);
  });
  connect(controller_, &widgets::RunController::sweepStarted, this, [this](const SweepResult& frame) {
    result_model_->beginSweep(frame);
    tabs_->setCurrentWidget(frame.spec.second ? static_cast<QWidget*>(surface_) : plot_);
  });
  connect(controller_, &widgets::RunController::sweepPointReady, result_model_,
          &widgets::ResultModel::addSweepPoint);
  connect(controller_, &widgets::RunController::sweepFinished, this, [this](const SweepResult& result) {
    result_model_->finishSweep(result);
    showEnded(result.cancelled);
  });
  connect(controller_, &widgets::RunController::failed, this,
          [this](const QString& message, std::shared_ptr<const InputError> refusal) {
            // An input refusal (a swept value the scenario cannot take, a sweep over its limits)
            // in the window's words (docs/gui.md, "Messages"); any other failure is the core's
            // message, English by contract.
            const auto text = [message, refusal] {
              return refusal ? widgets::refusalForPeople(*refusal) : message;
            };
            run_bar_->showIdle();
            run_bar_->showMessage(text());
            showStatus(text);
          });
  connect(controller_, &widgets::RunController::idle, this, [this] {
    run_bar_->setBusy(false);
    updateAllowed();
  });
}

void MainWindow::restoreWindowGeometry() {
  QSettings settings;
  if (restoreGeometry(settings.value(QStringLiteral("geometry")).toByteArray())) {
    fitToScreen(this);  // saved on another screen, perhaps a larger one
    return;
  }
  // First start: most of the screen, centred, rather than the layouts' minimum (docs/gui.md).
  if (const QScreen* screen = QGuiApplication::primaryScreen()) {
    const QRect available = screen->availableGeometry();
    const QSize size(available.width() * 4 / 5, available.height() * 17 / 20);
    resize(size.expandedTo(minimumSizeHint()).boundedTo(available.size()));
    move(available.center() - rect().center());
  }
}

MainWindow::~MainWindow() = default;

void MainWindow::buildMenus() {
  file_menu_ = menuBar()->addMenu(QString());
  connect(add_action(file_menu_, QT_TR_NOOP("&New"), QKeySequence::New), &QAction::triggered, this, [this] {
    if (!maybeSave()) return;
    model_->setScenario(Scenario{});
    startDocument({});
  });
  connect(add_action(file_menu_, QT_TR_NOOP("&Open…"), QKeySequence::Open), &QAction::triggered, this,
          [this] {
            if (!maybeSave()) return;
            const QString path = QFileDialog::getOpenFileName(this, tr("Open scenario"), startFolder(),
                                                              tr("Scenario files (*.json);;All files (*)"));
            if (!path.isEmpty()) openFile(path);
          });
  recent_menu_ = file_menu_->addMenu(QString());
  presets_menu_ = file_menu_->addMenu(QString());
  for (const PresetInfo& p : preset_list()) {
    QAction* action = presets_menu_->addAction(QString::fromStdString(p.name));
    action->setToolTip(QString::fromStdString(p.description));
    connect(action, &QAction::triggered, this, [this, name = QString::fromStdString(p.name)] {
      if (maybeSave()) loadPreset(name);
    });
  }
  file_menu_->addSeparator();
  connect(add_action(file_menu_, QT_TR_NOOP("&Save"), QKeySequence::Save), &QAction::triggered, this, [this] {
    if (model_->filePath().isEmpty())
      saveAs();
    else
      saveTo(model_->filePath());
  });
  QAction* save_as = add_action(file_menu_, QT_TR_NOOP("Save &As…"));
  // QKeySequence::SaveAs is empty on some platforms: Ctrl+Shift+S everywhere.
  save_as->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S)});
  connect(save_as, &QAction::triggered, this, &MainWindow::saveAs);
  file_menu_->addSeparator();
  connect(add_action(file_menu_, QT_TR_NOOP("Export results as &CSV…")), &QAction::triggered, this,
          [this] { exportResults(false); });
  connect(add_action(file_menu_, QT_TR_NOOP("Export results as &JSON…")), &QAction::triggered, this,
          [this] { exportResults(true); });
  file_menu_->addSeparator();
  connect(add_action(file_menu_, QT_TR_NOOP("&Quit"), QKeySequence::Quit), &QAction::triggered, this,
          &QWidget::close);

  language_menu_ = menuBar()->addMenu(QString());
  auto* group = new QActionGroup(this);
  const QString current = QSettings().value(QStringLiteral("language"), QStringLiteral("en")).toString();
  for (const auto& [code, name] : availableLanguages()) {
    QAction* action = language_menu_->addAction(name);  // each language in its own words
    action->setCheckable(true);
    action->setChecked(code == current);
    action->setData(code);
    group->addAction(action);
    connect(action, &QAction::triggered, this, [this, code = code] { setLanguage(code); });
  }
  help_menu_ = menuBar()->addMenu(QString());
  connect(add_action(help_menu_, QT_TR_NOOP("The &accuracy limit…")), &QAction::triggered, this,
          [this] { QMessageBox::information(this, tr("The accuracy limit"), widgets::boundExplanation()); });
  connect(add_action(help_menu_, QT_TR_NOOP("&User guide…"), QKeySequence::HelpContents), &QAction::triggered,
          this, [this] { showUserGuide(this, QSettings().value(QStringLiteral("language")).toString()); });
  connect(add_action(help_menu_, QT_TR_NOOP("&About compensim…")), &QAction::triggered, this,
          [this] { QMessageBox::about(this, tr("About compensim"), aboutText()); });
  rebuildRecentMenu();
}

void MainWindow::retranslate() {
  file_menu_->setTitle(tr("&File"));
  recent_menu_->setTitle(tr("Open &Recent"));
  presets_menu_->setTitle(tr("&Presets"));
  language_menu_->setTitle(tr("&Language"));
  help_menu_->setTitle(tr("&Help"));
  retranslateEditMenu();
  if (tools_menu_) tools_menu_->setTitle(tr("&Tools"));
  for (QAction* action : findChildren<QAction*>()) {
    const QByteArray source = action->property(kSourceText).toByteArray();
    if (!source.isEmpty()) action->setText(tr(source.constData()));
  }
  tabs_->setTabText(0, tr("Error vs parameter"));
  tabs_->setTabText(1, tr("3-D surface"));
  tabs_->setTabText(2, tr("Results table"));
  tabs_->setTabText(tabs_->indexOf(budget_), widgets::BudgetPanel::title());
  if (status_message_) statusBar()->showMessage(status_message_());
  updateTitle();
  updateAllowed();
}

void MainWindow::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QMainWindow::changeEvent(event);
}

void MainWindow::updateTitle() {
  const QString name = model_->filePath().isEmpty() ? QString::fromStdString(model_->scenario().name)
                                                    : QFileInfo(model_->filePath()).fileName();
  setWindowTitle(name + (model_->isModified() ? QStringLiteral(" *") : QString()) +
                 QStringLiteral(" — compensim"));
}

void MainWindow::updateAllowed() {
  if (controller_->isRunning()) return;
  const auto kinds = monte_carlo_->estimators();
  if (model_->hasErrors()) {
    model_->checkPlan({});  // an invalid field first: no plan advice beside it
    run_bar_->setAllowed(false, false, tr("Fix the marked fields first: %1").arg(model_->errorSummary()));
    return;
  }
  if (kinds.empty()) {
    model_->checkPlan({});
    run_bar_->setAllowed(false, false, tr("Choose at least one estimator."));
    return;
  }
  QString sweep_error;
  const auto sweep = sweep_panel_->spec(&sweep_error);
  // The CLI's bound on a sweep's size (docs/cli.md, "Sweeps"), before any point is built; the
  // window has no --allow-large.
  if (sweep) {
    const double readings = sweep_readings(model_->scenario(), *sweep);
    if (readings > kMaxSweepReadings)
      sweep_error = tr("%1 points × %2 trials take %3 simulated readings, over the limit of %4; use fewer "
                       "points or trials")
                        .arg(sweep_point_count(*sweep))
                        .arg(model_->scenario().trials)
                        .arg(readings, 0, 'g', 3)
                        .arg(kMaxSweepReadings, 0, 'g', 3);
  }
  const bool sweep_ok = sweep && sweep_error.isEmpty();
  QString why;
  // One line naming the estimators, then what to do; the core's reasons in full in the tooltip,
  // so that the status line stays short whatever the number of estimators.
  const auto degenerate = model_->checkPlan(kinds);
  QStringList names, advice, reasons;
  for (const auto& d : degenerate) {
    names << QString::fromLatin1(to_string(d.kind));
    reasons << tr("Degenerate for %1, %2").arg(QString::fromLatin1(to_string(d.kind)), d.reason);
    if (!advice.contains(d.advice.sentence)) advice << d.advice.sentence;
  }
  if (!degenerate.empty())
    why = tr("Run is off: the plan is degenerate for %1 (the reasons: hover here).")
              .arg(names.join(QStringLiteral(", ")));
  for (const QString& sentence : advice) why += QStringLiteral("\n") + tr("What to do: %1").arg(sentence);
  if (!sweep_ok)
    why += (why.isEmpty() ? QString() : QStringLiteral("\n")) + tr("Sweep is off: %1").arg(sweep_error);
  run_bar_->setAllowed(degenerate.empty(), sweep_ok, why, reasons.join(QStringLiteral("\n")));
}

void MainWindow::startRun() {
  controller_->startRun(model_->scenario(), monte_carlo_->estimators(), monte_carlo_->threads());
}

void MainWindow::startSweep() {
  if (!run_bar_->sweepButton()->isEnabled()) return;  // a shortcut while the sweep is refused
  QString error;
  const auto spec = sweep_panel_->spec(&error);
  if (!spec) return;
  if (spec->second) {  // the surface's OpenGL set-up happens now, before the run starts
    tabs_->setCurrentWidget(surface_);
    surface_->prepareView(*spec);
  }
  controller_->startSweep(model_->scenario(), *spec, monte_carlo_->estimators(), monte_carlo_->threads());
}

void MainWindow::showEnded(bool cancelled) {
  run_bar_->showEnded(result_model_->trialsDone(), result_model_->trialsRequested(), cancelled);
  showStatus([this] { return result_model_->endedMessage(); });
}

void MainWindow::showStatus(std::function<QString()> message) {
  status_message_ = std::move(message);
  if (status_message_)
    statusBar()->showMessage(status_message_());
  else
    statusBar()->clearMessage();
}

void MainWindow::loadPreset(const QString& name) {
  if (auto preset = find_preset(name.toStdString())) {
    model_->setScenario(*preset);
    startDocument(name);
  }
}

void MainWindow::startDocument(const QString& preset) {
  history_->clear();
  preset_origin_ = preset;
  retranslateEditMenu();
  rememberSession();
}

void MainWindow::rememberSession() {
  if (!session_ready_) return;
  QSettings settings;
  settings.setValue(QStringLiteral("session/file"), model_->filePath());
  settings.setValue(QStringLiteral("session/preset"),
                    model_->filePath().isEmpty() ? preset_origin_ : QString());
}

QString MainWindow::startFolder() const {
  // The folder of the last file opened or saved; at first the user's documents, not the working
  // directory, which for a program started from the desktop is "/".
  const QString last = QSettings().value(QStringLiteral("lastFolder")).toString();
  if (!last.isEmpty() && QFileInfo(last).isDir()) return last;
  const QString documents = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
  return QFileInfo(documents).isDir() ? documents : QDir::homePath();
}

bool MainWindow::restoreSession() {
  QSettings settings;
  const QString file = settings.value(QStringLiteral("session/file")).toString();
  const QString preset = settings.value(QStringLiteral("session/preset")).toString();
  if (!file.isEmpty()) {
    if (!QFileInfo(file).isFile()) return false;  // moved or deleted since: the default stays
    return openFile(file);
  }
  if (preset.isEmpty() || !find_preset(preset.toStdString())) return false;
  loadPreset(preset);
  return true;
}

void MainWindow::buildEditMenu() {
  // docs/gui.md, "Undo": one history for the fields' edits and the plans the search puts in.
  edit_menu_ = new QMenu(this);
  menuBar()->insertMenu(language_menu_->menuAction(), edit_menu_);
  QUndoStack* stack = history_->stack();
  undo_action_ = edit_menu_->addAction(QString(), stack, &QUndoStack::undo);
  undo_action_->setShortcut(QKeySequence::Undo);
  redo_action_ = edit_menu_->addAction(QString(), stack, &QUndoStack::redo);
  redo_action_->setShortcut(QKeySequence::Redo);
  edit_menu_->addSeparator();
  reset_action_ = edit_menu_->addAction(QString(), this, [this] {
    // The preset itself, unmodified, unless the document has been saved to a file since.
    if (auto preset = find_preset(preset_origin_.toStdString()))
      history_->replace(*preset, tr("reset to preset %1").arg(preset_origin_));
  });
  for (auto signal : {&QUndoStack::canUndoChanged, &QUndoStack::canRedoChanged})
    connect(stack, signal, this, &MainWindow::retranslateEditMenu);
  for (auto signal : {&QUndoStack::undoTextChanged, &QUndoStack::redoTextChanged})
    connect(stack, signal, this, &MainWindow::retranslateEditMenu);
}

void MainWindow::retranslateEditMenu() {
  if (!edit_menu_) return;
  const QUndoStack* stack = history_->stack();
  edit_menu_->setTitle(tr("&Edit"));
  undo_action_->setText(stack->canUndo() ? tr("&Undo %1").arg(stack->undoText()) : tr("&Undo"));
  redo_action_->setText(stack->canRedo() ? tr("&Redo %1").arg(stack->redoText()) : tr("&Redo"));
  undo_action_->setEnabled(stack->canUndo());
  redo_action_->setEnabled(stack->canRedo());
  reset_action_->setText(preset_origin_.isEmpty() ? tr("Reset to preset")
                                                  : tr("Reset to preset %1").arg(preset_origin_));
  reset_action_->setEnabled(!preset_origin_.isEmpty());
}

bool MainWindow::openFile(const QString& path) {
  std::string text;
  try {
    // The CLI's reader and limit (docs/cli.md, "Input and output files"): regular files only.
    text = read_text_file(QFile::encodeName(path).toStdString(), kMaxScenarioFileBytes);
  } catch (const FileError& e) {
    QMessageBox::warning(this, tr("Open scenario"),
                         tr("Cannot open %1:\n%2").arg(path, QString::fromUtf8(e.what())));
    return false;
  }
  try {
    model_->setScenario(parse_scenario(text), path);
    startDocument({});
  } catch (const InputError& e) {
    QMessageBox::warning(this, tr("Open scenario"),
                         tr("%1 is not a valid scenario:\n%2").arg(path, widgets::refusalForPeople(e)));
    return false;
  } catch (const DataFileError& e) {  // its truth.earth_field needs the model (docs/earth-field.md)
    QMessageBox::warning(this, tr("Open scenario"),
                         tr("Cannot open %1:\n%2").arg(path, QString::fromUtf8(e.what())));
    return false;
  }
  rememberRecent(path);
  return true;
}

bool MainWindow::saveTo(const QString& path) {
  if (refuseInvalidSave()) return false;
  try {
    // Atomic for a regular file, in place for a symlink's target (docs/cli.md, "Input and output files").
    write_file(QFile::encodeName(path).toStdString(), to_json_text(model_->scenario()) + "\n");
  } catch (const FileError& e) {
    QMessageBox::warning(this, tr("Save scenario"),
                         tr("Cannot save the scenario:\n%1").arg(QString::fromUtf8(e.what())));
    return false;
  }
  model_->setFilePath(path);
  model_->setModified(false);
  history_->markSaved();
  rememberRecent(path);
  rememberSession();
  updateTitle();
  statusBar()->showMessage(tr("Scenario saved to %1").arg(QDir::toNativeSeparators(path)),
                           widgets::kConfirmationTimeout_ms);
  return true;
}

bool MainWindow::refuseInvalidSave() {
  // docs/gui.md, "Files": a file holds only values that are on screen and valid.
  const auto why = [this]() -> QString {
    if (model_->hasErrors())
      return tr("Not saved: fix the marked fields first: %1").arg(model_->errorSummary());
    if (!sweep_panel_->stored())
      return tr("Not saved: fix the sweep set-up first: %1").arg(sweep_panel_->readback());
    return {};
  };
  if (why().isEmpty()) return false;
  showStatus(why);
  return true;
}

bool MainWindow::saveAs() {
  if (refuseInvalidSave()) return false;
  QString path =
      QFileDialog::getSaveFileName(this, tr("Save scenario"), startFolder(), tr("Scenario files (*.json)"));
  if (path.isEmpty()) return false;
  if (!path.endsWith(QLatin1String(".json"))) path += QStringLiteral(".json");
  return saveTo(path);
}

bool MainWindow::maybeSave() {
  if (!model_->isModified()) return true;
  const auto answer =
      QMessageBox::question(this, tr("Unsaved changes"), tr("The scenario has unsaved changes. Save them?"),
                            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  if (answer == QMessageBox::Save)
    return model_->filePath().isEmpty() ? saveAs() : saveTo(model_->filePath());
  return answer == QMessageBox::Discard;
}

void MainWindow::exportResults(bool json) {
  if (result_model_->kind() == widgets::ResultModel::Kind::None) {
    QMessageBox::information(this, tr("Export results"), tr("No results yet: press Run or Sweep."));
    return;
  }
  const QString path = QFileDialog::getSaveFileName(this, tr("Export results"), startFolder(),
                                                    json ? tr("JSON (*.json)") : tr("CSV (*.csv)"));
  if (!path.isEmpty() && !exportResultsTo(path, json))
    QMessageBox::warning(this, tr("Export results"),
                         tr("Cannot export the results:\n%1").arg(last_write_error_));
}

bool MainWindow::exportResultsTo(const QString& requested_path, bool json) {
  const auto run = result_model_->run();
  const auto sweep = result_model_->sweep();
  last_write_error_ = tr("No results yet: press Run or Sweep.");
  if (!run && !sweep) return false;
  // A name typed without its extension gets the format's.
  const QString suffix = json ? QStringLiteral(".json") : QStringLiteral(".csv");
  const QString path =
      QFileInfo(requested_path).suffix().isEmpty() ? requested_path + suffix : requested_path;
  std::ostringstream text;
  if (json)
    text << (sweep ? sweep_document(*sweep) : run_document(*run)).dump(2) << "\n";
  else if (sweep)
    write_sweep_csv(text, *sweep);
  else
    write_run_csv(text, *run);
  try {
    write_file(QFile::encodeName(path).toStdString(), text.str());
  } catch (const FileError& e) {
    last_write_error_ = QString::fromUtf8(e.what());
    return false;
  }
  statusBar()->showMessage(tr("Results written to %1").arg(QDir::toNativeSeparators(path)),
                           widgets::kConfirmationTimeout_ms);
  return true;
}

void MainWindow::rememberRecent(const QString& path) {
  QSettings settings;
  QStringList recent = settings.value(QStringLiteral("recentFiles")).toStringList();
  const QString absolute = QFileInfo(path).absoluteFilePath();
  recent.removeAll(absolute);
  recent.prepend(absolute);
  while (recent.size() > kMaxRecentFiles) recent.removeLast();
  settings.setValue(QStringLiteral("recentFiles"), recent);
  settings.setValue(QStringLiteral("lastFolder"), QFileInfo(path).absolutePath());
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  recent_menu_->clear();
  for (const QString& path : QSettings().value(QStringLiteral("recentFiles")).toStringList())
    connect(recent_menu_->addAction(path), &QAction::triggered, this, [this, path] {
      if (maybeSave()) openFile(path);
    });
  recent_menu_->setEnabled(!recent_menu_->isEmpty());
}

void MainWindow::setLanguage(const QString& code) {
  rememberWantedSize();
  applyLanguage(code);
  keepOnScreen();
  QTimer::singleShot(0, this, &MainWindow::keepOnScreen);  // the texts polished late
  QSettings().setValue(QStringLiteral("language"), code);
  for (QAction* action : language_menu_->actions()) action->setChecked(action->data().toString() == code);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!maybeSave()) {
    event->ignore();
    return;
  }
  controller_->cancel();
  QSettings().setValue(QStringLiteral("geometry"), saveGeometry());
  event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  const auto urls = event->mimeData()->urls();
  if (urls.size() == 1 && urls.front().isLocalFile() &&
      urls.front().toLocalFile().endsWith(QLatin1String(".json")))
    event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  const QString path = event->mimeData()->urls().front().toLocalFile();
  if (maybeSave()) openFile(path);
  event->acceptProposedAction();
}

}  // namespace compensim::gui
