#pragma once
#include <QMainWindow>
#include <QTimer>
#include <memory>
#include <optional>

#include "common/chart.hpp"
#include "common/mission_script.hpp"
#include "console_session.hpp"
#include "map_painter.hpp"

class QLabel;

namespace starfish {

class CommandPanel;
class LinkPanel;
class MapWidget;
class PlotsPanel;
class StatusPanel;

// The operator's console (thesis 3.6.1, Fig. 3.10): the vehicle only as the acoustic link shows
// it, and commanded the same way. A map with the status beside it and the commands under it; the
// plots and the link's frames in tabs below.
class ConsoleWindow final : public QMainWindow {
  Q_OBJECT

 public:
  struct Settings {
    std::optional<MissionScript> script;     // --mission FILE
    std::uint32_t script_crc32 = 0;          // of that file's bytes, for the script check
    std::shared_ptr<const Chart> chart;      // --chart FILE, or the mothership configuration's
    double mothership_x = 0, mothership_y = 0;
  };
  ConsoleWindow(std::unique_ptr<ConsoleSession> session, Settings settings, QWidget* parent = nullptr);
  ~ConsoleWindow() override;

  ConsoleSession& session() { return *session_; }
  MapWidget& map() { return *map_; }
  StatusPanel& status() { return *status_; }
  CommandPanel& commands() { return *commands_; }
  // What the map shows now, from the link alone (plus the truth when asked for).
  MapContent mapContent() const;

 private:
  void refresh();
  void showScriptCheck();
  void openModify(std::optional<int> dragged_leg, double x, double y);
  std::vector<ccl::Waypoint> missionWaypoints() const;
  const Mission* chosenMission() const;

  std::unique_ptr<ConsoleSession> session_;
  Settings settings_;
  MapWidget* map_;
  StatusPanel* status_;
  CommandPanel* commands_;
  PlotsPanel* plots_;
  LinkPanel* link_;
  QLabel *cursor_, *clock_, *script_;
  QTimer ages_;  // the last status's age grows without any frame
};

}  // namespace starfish
