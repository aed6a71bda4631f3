// The Truth panel's own editors for truth.earth_field (docs/earth-field.md, docs/gui.md): where
// H and Z come from, the place list, and the model's H and Z shown read-only. Every change goes
// through ScenarioModel::setField like any other field's; the object's own fields (latitude,
// longitude, height, date) have the ordinary editors of the table's rows.
#pragma once

#include <QLabel>
#include <QString>
#include <QWidget>

#include "scenario/scenario_model.h"

class QComboBox;

namespace compensim::widgets {

/// A combo box bound to the scenario: it shows the scenario's state (refresh), offers choices in
/// the interface's language (retranslate), and turns a choice into a change of the model (choose).
class ModelComboEditor : public QWidget {
  Q_OBJECT

 public:
  QComboBox* comboBox() const { return combo_; }

 protected:
  ModelComboEditor(ScenarioModel* model, const QString& object_name, QWidget* parent);
  /// Fills the combo box and connects it: called by each subclass's constructor, once its own
  /// members exist (a constructor cannot call the overrides).
  void start();
  void changeEvent(QEvent* event) override;
  virtual void refresh() = 0;
  virtual void retranslate() = 0;
  virtual void choose(int index) = 0;

  ScenarioModel* model_;
  QComboBox* combo_;
};

/// "H and Z given" or "from WMM2025 at a place and date": leaves truth.earth_field out, or
/// gives it (the place last given in this window, else the first of the list, on today's date
/// within the model's validity).
class EarthFieldSourceEditor : public ModelComboEditor {
  Q_OBJECT

 public:
  explicit EarthFieldSourceEditor(ScenarioModel* model, QWidget* parent = nullptr);

 private:
  void refresh() override;
  void retranslate() override;
  void choose(int index) override;

  QString last_place_;  ///< truth.earth_field's JSON when it was last given
};

/// The ports and airfields of earth_field_places(), and "custom latitude/longitude": choosing
/// a place sets the object's latitude, longitude and height in one change.
class EarthFieldPlaceEditor : public ModelComboEditor {
  Q_OBJECT

 public:
  explicit EarthFieldPlaceEditor(ScenarioModel* model, QWidget* parent = nullptr);

 private:
  void refresh() override;
  void retranslate() override;
  void choose(int index) override;
};

/// "H = … µT, Z = … µT", the values the model gives the scenario (read-only).
class ResolvedFieldLabel : public QLabel {
  Q_OBJECT

 public:
  explicit ResolvedFieldLabel(ScenarioModel* model, QWidget* parent = nullptr);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void refresh();

  ScenarioModel* model_;
};

}  // namespace compensim::widgets
