#pragma once
#include <QDialog>
#include <optional>
#include <vector>

#include "ccl/command.hpp"

class QLabel;
class QSpinBox;
class QTableWidget;

namespace starfish {

// MODIFY_PATH as a table: from mission leg `first`, up to four points X, Y (local metres) and depth.
// Filled from the loaded mission's legs; a point dragged on the map comes in changed.
class ModifyDialog final : public QDialog {
  Q_OBJECT

 public:
  ModifyDialog(std::vector<ccl::Waypoint> legs, int first, QWidget* parent = nullptr);
  // The command, once accepted with points the frame can carry.
  std::optional<ccl::Command> command() const { return command_; }
  void setPoint(int row, const ccl::Waypoint& point);

 private:
  void fillFrom(int first);
  void check();

  std::vector<ccl::Waypoint> legs_;
  QSpinBox *first_, *count_;
  QTableWidget* points_;
  QLabel* problem_;
  std::optional<ccl::Command> command_;
};

}  // namespace starfish
