#include "scenario/scenario_history.h"

#include <QUndoCommand>
#include <QUndoStack>

#include "common/param_labels.h"
#include "scenario/scenario_model.h"

namespace compensim::widgets {
namespace {

/// One change of the scenario: the whole scenario before and after (nothing else can drift).
/// Whether the document is modified after an undo or redo is whether it then differs from the
/// document as last loaded or saved (ScenarioHistory::differsFromSaved), so that an undo across
/// a save shows the document modified, and one back to the saved state unmodified.
class ScenarioCommand : public QUndoCommand {
 public:
  ScenarioCommand(ScenarioHistory* history, ScenarioModel* model, Scenario before, Scenario after,
                  QString path, const QString& text, bool applied)
      : QUndoCommand(text),
        history_(history),
        model_(model),
        before_(std::move(before)),
        after_(std::move(after)),
        path_(std::move(path)),
        applied_(applied) {}

  void redo() override {
    // A field's edit is already on screen when it is recorded: its first redo is a no-op.
    if (applied_) {
      applied_ = false;
      return;
    }
    apply(after_);
  }
  void undo() override { apply(before_); }

  /// Keystrokes in one field are one command: the later edit of the same field extends this one.
  int id() const override { return path_.isEmpty() ? -1 : 1; }
  bool mergeWith(const QUndoCommand* other) override {
    const auto* next = static_cast<const ScenarioCommand*>(other);
    if (next->path_ != path_) return false;
    after_ = next->after_;
    // Typed back to where it started ("360" → "3" → "36" → "360"): the step is dropped.
    if (to_json_text(after_) == to_json_text(before_)) setObsolete(true);
    return true;
  }

 private:
  void apply(const Scenario& scenario) {
    model_->setScenario(scenario, model_->filePath());
    model_->setModified(history_->differsFromSaved());
  }

  ScenarioHistory* history_;
  ScenarioModel* model_;
  Scenario before_, after_;
  QString path_;  ///< the field (or part of the sweep set-up) edited; empty for a whole scenario
  bool applied_;
};

}  // namespace

ScenarioHistory::ScenarioHistory(ScenarioModel* model, QObject* parent)
    : QObject(parent), model_(model), stack_(new QUndoStack(this)) {
  clear();
  connect(model_, &ScenarioModel::fieldApplied, this, &ScenarioHistory::recordEdit);
  // Whatever replaced the scenario (a command of this stack, or a new document), it is now the
  // state the next command starts from.
  connect(model_, &ScenarioModel::scenarioReplaced, this, [this] { last_ = model_->scenario(); });
  // A sweep set-up adopted quietly (a document without one takes the panel's) is part of the
  // state too, or undoing the next sweep edit would go back to no set-up at all.
  connect(model_, &ScenarioModel::sweepChanged, this, [this] { last_.sweep = model_->scenario().sweep; });
}

void ScenarioHistory::recordEdit(const QString& path) {
  const Scenario before = last_;
  last_ = model_->scenario();
  // A value typed back to what it was (after an invalid one, say) changes nothing: no step.
  if (to_json_text(before) == to_json_text(last_)) return;
  // Every part of the sweep set-up ("sweep.values", …) is named as the set-up.
  const QString what =
      path.startsWith(QLatin1String("sweep")) ? tr("the sweep set-up") : fieldLabel(path.toStdString()).name;
  stack_->push(new ScenarioCommand(this, model_, before, last_, path, tr("edit %1").arg(what), true));
}

void ScenarioHistory::replace(const Scenario& scenario, const QString& text) {
  stack_->push(new ScenarioCommand(this, model_, model_->scenario(), scenario, QString(), text, false));
}

void ScenarioHistory::clear() {
  stack_->clear();
  last_ = saved_ = model_->scenario();
}

void ScenarioHistory::markSaved() {
  saved_ = model_->scenario();
  stack_->setClean();  // QUndoStack merges no command into the one at its clean state
}

bool ScenarioHistory::differsFromSaved() const {
  return to_json_text(model_->scenario()) != to_json_text(saved_);
}

}  // namespace compensim::widgets
