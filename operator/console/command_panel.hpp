#pragma once
#include <QWidget>
#include <map>

#include "ccl/command.hpp"
#include "command_rules.hpp"

class QPushButton;
class QSpinBox;

namespace starfish {

// The operator's commands, each a button that is disabled, with a tooltip saying why, when it
// makes no sense now (command_rules.hpp). EMERGENCY asks to be confirmed. Shortcuts: F6 abort to
// the start, Shift+F6 abort now, F7 abort to the next point, F8 abort to the destination, F4 stop,
// Ctrl+Shift+E emergency.
class CommandPanel final : public QWidget {
  Q_OBJECT

 public:
  explicit CommandPanel(QWidget* parent = nullptr);
  // Enables each button by the rules; `context_of(code)` gives what the rules need.
  void refresh(const std::function<CommandContext(ccl::Command::Code)>& context_of);
  int missionNumber() const;
  void setMissionNumbers(const std::vector<int>& numbers);
  QPushButton* button(ccl::Command::Code code) const { return buttons_.at(code); }

 signals:
  void commandRequested(ccl::Command command);  // every button but MODIFY_PATH
  void modifyRequested();                       // the path editor should open

 private:
  void add(ccl::Command::Code code, const QString& text, const QKeySequence& shortcut, int row, int column);
  void clicked(ccl::Command::Code code);

  std::map<ccl::Command::Code, QPushButton*> buttons_;
  QSpinBox* mission_;
};

}  // namespace starfish
