// Undo and redo of the scenario's edits (docs/gui.md, "Undo"). Every valid change of a field is
// a command, a run of keystrokes in one field one command; a whole scenario put in at once (a
// best plan used, Edit → Reset to preset) is one command too. New, Open and a preset are a new
// document: they start a fresh history (clear()).
#pragma once

#include <QObject>
#include <QString>

#include "compensim/scenario.h"

class QUndoStack;

namespace compensim::widgets {

class ScenarioModel;

class ScenarioHistory : public QObject {
  Q_OBJECT

 public:
  explicit ScenarioHistory(ScenarioModel* model, QObject* parent = nullptr);

  QUndoStack* stack() const { return stack_; }
  /// Replaces the whole scenario (keeping the file it belongs to) as one undoable command;
  /// `modified_after` false when the result is the document as loaded (a reset to its preset).
  void replace(const Scenario& scenario, const QString& text, bool modified_after = true);
  /// Forgets every command: the scenario on screen is a new document.
  void clear();

 private:
  void recordEdit(const QString& path);

  ScenarioModel* model_;
  QUndoStack* stack_;
  Scenario last_;               ///< the scenario as the last command (or clear) left it
  bool last_modified_ = false;  ///< and its modified flag
};

}  // namespace compensim::widgets
