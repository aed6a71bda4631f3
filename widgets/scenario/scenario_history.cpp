#include "scenario/scenario_history.h"

#include <QUndoCommand>
#include <QUndoStack>

#include "plots/param_labels.h"
#include "scenario/scenario_model.h"

namespace compensim::widgets {
namespace {

/// One change of the scenario: the whole scenario before and after (nothing else can drift),
/// and the modified flag before, so that undoing back to a saved state shows it saved.
class ScenarioCommand : public QUndoCommand {
 public:
  ScenarioCommand(ScenarioModel* model, Scenario before, bool was_modified, Scenario after, QString path,
                  const QString& text, bool applied, bool modified_after = true)
      : QUndoCommand(text),
        model_(model),
        before_(std::move(before)),
        after_(std::move(after)),
        was_modified_(was_modified),
        path_(std::move(path)),
        applied_(applied),
        modified_after_(modified_after) {}

  void redo() override {
    // A field's edit is already on screen when it is recorded: its first redo is a no-op.
    if (applied_) {
      applied_ = false;
      return;
    }
    apply(after_, modified_after_);
  }
  void undo() override { apply(before_, was_modified_); }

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
  void apply(const Scenario& scenario, bool modified) {
    model_->setScenario(scenario, model_->filePath());
    model_->setModified(modified);
  }

  ScenarioModel* model_;
  Scenario before_, after_;
  bool was_modified_;
  QString path_;  ///< the field edited; empty for a whole scenario put in at once
  bool applied_;
  bool modified_after_;  ///< false for a reset to the very preset the document was loaded from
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
  connect(model_, &ScenarioModel::modifiedChanged, this,
          [this](bool modified) { last_modified_ = modified; });
}

void ScenarioHistory::recordEdit(const QString& path) {
  const Scenario before = last_;
  const bool was_modified = last_modified_;
  last_ = model_->scenario();
  last_modified_ = model_->isModified();
  // A value typed back to what it was (after an invalid one, say) changes nothing: no step.
  if (to_json_text(before) == to_json_text(last_)) return;
  const QString what =
      path == QLatin1String("sweep") ? tr("the sweep set-up") : fieldLabel(path.toStdString()).name;
  stack_->push(new ScenarioCommand(model_, before, was_modified, last_, path, tr("edit %1").arg(what), true));
}

void ScenarioHistory::replace(const Scenario& scenario, const QString& text, bool modified_after) {
  stack_->push(new ScenarioCommand(model_, model_->scenario(), model_->isModified(), scenario, QString(),
                                   text, false, modified_after));
}

void ScenarioHistory::clear() {
  stack_->clear();
  last_ = model_->scenario();
  last_modified_ = model_->isModified();
}

}  // namespace compensim::widgets
