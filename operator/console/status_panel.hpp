#pragma once
#include <QLabel>
#include <QWidget>
#include <map>
#include <string>

#include "operator/backend/vehicle_picture.hpp"

namespace starfish {

// Every MDAT_STATUS_STARFISH field with its unit, and the age of the last status frame: amber
// after two frame periods without one, red after four (docs/console.md).
class StatusPanel final : public QWidget {
  Q_OBJECT

 public:
  explicit StatusPanel(double frame_period_s, QWidget* parent = nullptr);
  void refresh(const VehiclePicture& picture, TimeUs now);
  // The shown text of a field ("mode", "depth", ..., "age"), for tests.
  QString valueOf(const std::string& field) const;

 private:
  void set(const std::string& field, const QString& text);

  double frame_period_s_;
  std::map<std::string, QLabel*> values_;
};

// Status ages (seconds) to colour: within two frame periods normal, within four amber, else red.
enum class Staleness { Fresh, Late, Stale };
Staleness stalenessOf(double age_s, double frame_period_s);

}  // namespace starfish
