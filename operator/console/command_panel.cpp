#include "command_panel.hpp"

#include <QGridLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>

namespace starfish {

using Code = ccl::Command::Code;

CommandPanel::CommandPanel(QWidget* parent) : QWidget(parent) {
  auto* grid = new QGridLayout(this);
  mission_ = new QSpinBox;
  mission_->setObjectName("mission_number");
  mission_->setRange(1, 255);
  mission_->setPrefix("mission ");
  grid->addWidget(mission_, 0, 0);
  add(Code::Start, "Start", {}, 0, 1);
  add(Code::AbortToStart, "Abort to start (F6)", Qt::Key_F6, 1, 0);
  add(Code::AbortImmediate, "Abort now (Shift+F6)", QKeySequence("Shift+F6"), 1, 1);
  add(Code::AbortNextPoint, "Abort to next point (F7)", Qt::Key_F7, 2, 0);
  add(Code::AbortToDestination, "Abort to destination (F8)", Qt::Key_F8, 2, 1);
  add(Code::Stop, "Stop (F4)", Qt::Key_F4, 3, 0);
  add(Code::Continue, "Continue", {}, 3, 1);
  add(Code::ModifyPath, "Modify path…", {}, 4, 0);
  add(Code::Emergency, "EMERGENCY (Ctrl+Shift+E)", QKeySequence("Ctrl+Shift+E"), 4, 1);
  buttons_.at(Code::Emergency)->setStyleSheet("QPushButton:enabled { background: #c00000; color: white; font-weight: bold }");
}

void CommandPanel::add(Code code, const QString& text, const QKeySequence& shortcut, int row, int column) {
  auto* b = new QPushButton(text);
  QString name = QString(ccl::nameOf(code)).toLower();
  b->setObjectName(name);
  if (!shortcut.isEmpty()) b->setShortcut(shortcut);
  connect(b, &QPushButton::clicked, this, [this, code] { clicked(code); });
  static_cast<QGridLayout*>(layout())->addWidget(b, row, column);
  buttons_[code] = b;
}

void CommandPanel::clicked(Code code) {
  if (code == Code::ModifyPath) {
    emit modifyRequested();
    return;
  }
  if (code == Code::Emergency &&
      QMessageBox::warning(this, "Emergency", "Drop the ballast and cut the power? The vehicle will rise and stay dark until recovered.",
                           QMessageBox::Yes | QMessageBox::Cancel, QMessageBox::Cancel) != QMessageBox::Yes)
    return;
  ccl::Command command;
  command.code = code;
  if (code == Code::Start) command.mission = mission_->value();
  emit commandRequested(command);
}

void CommandPanel::refresh(const std::function<CommandContext(Code)>& context_of) {
  for (auto& [code, b] : buttons_) {
    const std::string why = whyNot(code, context_of(code));
    b->setEnabled(why.empty());
    b->setToolTip(QString::fromStdString(why));
  }
}

int CommandPanel::missionNumber() const { return mission_->value(); }

void CommandPanel::setMissionNumbers(const std::vector<int>& numbers) {
  if (numbers.empty()) return;
  mission_->setRange(*std::min_element(numbers.begin(), numbers.end()), *std::max_element(numbers.begin(), numbers.end()));
  mission_->setValue(numbers.front());
}

}  // namespace starfish
