#pragma once
#include <QWidget>

#include "console_history.hpp"

class QLabel;
class QTableWidget;

namespace starfish {

// What crossed the acoustic link: each frame sent or received with its time, hex and decoded form;
// the commands with their sends and answers; the link's statistics.
class LinkPanel final : public QWidget {
  Q_OBJECT

 public:
  explicit LinkPanel(QWidget* parent = nullptr);
  void refresh(const OperatorLink& link, const ConsoleHistory& history);

 private:
  QTableWidget *frames_, *commands_;
  QLabel* statistics_;
  std::size_t frames_shown_ = 0;
};

}  // namespace starfish
