#include "status_panel.hpp"

#include <QGridLayout>
#include <iterator>
#include <cmath>

#include "ccl/state.hpp"

namespace starfish {
namespace {
struct Field {
  const char* key;
  const char* label;
};
constexpr Field kFields[] = {
    {"mode", "Mode"},           {"mission", "Mission"},         {"leg", "Leg"},
    {"abort", "Abort mode"},    {"depth", "Depth"},             {"altitude", "Altitude"},
    {"bearing", "Bearing"},     {"heading", "Heading"},         {"pitch", "Pitch"},
    {"roll", "Roll"},           {"speed", "Speed"},             {"thruster", "Thruster"},
    {"battery", "Battery"},     {"temperature", "Temperature"}, {"faults", "Faults"},
    {"position", "Position"},   {"time", "Vehicle time"},       {"command", "Last command ID"},
    {"sequence", "Sequence"},   {"age", "Last status"},
};

QString number(double v, int decimals, const char* unit) { return QString::number(v, 'f', decimals) + " " + unit; }
}  // namespace

Staleness stalenessOf(double age_s, double frame_period_s) {
  if (age_s <= 2 * frame_period_s) return Staleness::Fresh;
  if (age_s <= 4 * frame_period_s) return Staleness::Late;
  return Staleness::Stale;
}

StatusPanel::StatusPanel(double frame_period_s, QWidget* parent) : QWidget(parent), frame_period_s_(frame_period_s) {
  // Two columns of name and value, so the panel leaves the plots their height.
  auto* grid = new QGridLayout(this);
  grid->setVerticalSpacing(2);
  const int rows = (static_cast<int>(std::size(kFields)) + 1) / 2;
  for (int i = 0; i < static_cast<int>(std::size(kFields)); ++i) {
    const Field& f = kFields[i];
    auto* value = new QLabel("-");
    value->setObjectName(QString("status_") + f.key);
    value->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto* name = new QLabel(QString(f.label) + ":");
    name->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    const int column = i / rows * 2;
    grid->addWidget(name, i % rows, column);
    grid->addWidget(value, i % rows, column + 1);
    values_[f.key] = value;
  }
  grid->setColumnStretch(1, 1);
  grid->setColumnStretch(3, 1);
  values_["mode"]->setStyleSheet("font-weight: bold");
}

void StatusPanel::set(const std::string& field, const QString& text) { values_.at(field)->setText(text); }

QString StatusPanel::valueOf(const std::string& field) const { return values_.at(field)->text(); }

void StatusPanel::refresh(const VehiclePicture& picture, TimeUs now) {
  if (!picture.status) {
    set("age", "no status frame yet");
    return;
  }
  const ccl::Status& s = picture.status->value;
  set("mode", QString(ccl::nameOf(s.mode)).toUpper().replace('_', ' '));
  set("mission", s.mission ? QString::number(s.mission) : "none");
  set("leg", s.leg ? QString::number(*s.leg) : "none");
  set("abort", ccl::nameOf(s.abort_mode));
  set("depth", number(s.depth, 1, "m"));
  set("altitude", s.altitude ? number(*s.altitude, 1, "m") : "no bottom lock");
  set("bearing", number(s.bearing, 0, "°"));
  set("heading", number(s.heading, 0, "° over ground"));
  set("pitch", number(s.pitch, 0, "°"));
  set("roll", number(s.roll, 0, "°"));
  set("speed", number(s.speed, 2, "m/s"));
  set("thruster", number(s.thruster, 0, "%"));
  set("battery", number(s.battery, 0, "%"));
  set("temperature", number(s.temperature, 0, "°C"));
  QStringList faults;
  for (const std::string& name : ccl::faultNames(s.faults)) faults << QString::fromStdString(name);
  set("faults", faults.isEmpty() ? "none" : faults.join(", "));
  values_["faults"]->setStyleSheet(faults.isEmpty() ? "" : "color: #c00000; font-weight: bold");
  QString position = QString("%1°, %2°").arg(s.latitude, 0, 'f', 5).arg(s.longitude, 0, 'f', 5);
  if (picture.x && picture.y) position += QString("\nx %1 m, y %2 m").arg(*picture.x, 0, 'f', 0).arg(*picture.y, 0, 'f', 0);
  set("position", position);
  set("time", QString("%1:%2:%3").arg(s.time.hour, 2, 10, QChar('0')).arg(s.time.minute, 2, 10, QChar('0')).arg(s.time.second, 2, 10, QChar('0')));
  set("command", s.last_command_id ? QString::number(s.last_command_id) : "none");
  set("sequence", QString::number(s.sequence));
  const double age = std::max(0.0, toSeconds(now - picture.status->at));
  set("age", number(age, 0, "s ago"));
  const char* colours[] = {"color: #107010", "background: #ffbf00; color: black", "background: #d00000; color: white"};
  values_["age"]->setStyleSheet(colours[static_cast<int>(stalenessOf(age, frame_period_s_))]);
}

}  // namespace starfish
