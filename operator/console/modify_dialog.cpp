#include "modify_dialog.hpp"

#include <QDialogButtonBox>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include "common/numbers.hpp"

namespace starfish {

ModifyDialog::ModifyDialog(std::vector<ccl::Waypoint> legs, int first, QWidget* parent) : QDialog(parent), legs_(std::move(legs)) {
  setWindowTitle("Modify the path (MODIFY_PATH)");
  first_ = new QSpinBox;
  first_->setObjectName("modify_first");
  first_->setRange(0, 255);
  count_ = new QSpinBox;
  count_->setObjectName("modify_count");
  count_->setRange(1, 4);
  points_ = new QTableWidget(4, 3);
  points_->setObjectName("modify_points");
  points_->setHorizontalHeaderLabels({"x north (m)", "y east (m)", "depth (m)"});
  points_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  problem_ = new QLabel;
  problem_->setStyleSheet("color: #c00000");
  auto* form = new QFormLayout;
  form->addRow("first leg to replace:", first_);
  form->addRow("points to send:", count_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  buttons->button(QDialogButtonBox::Ok)->setText("Send");
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(points_);
  layout->addWidget(problem_);
  layout->addWidget(buttons);
  connect(buttons, &QDialogButtonBox::accepted, this, &ModifyDialog::check);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(first_, qOverload<int>(&QSpinBox::valueChanged), this, &ModifyDialog::fillFrom);
  first_->setValue(first);
  fillFrom(first);
}

void ModifyDialog::setPoint(int row, const ccl::Waypoint& w) {
  const double values[] = {w.x, w.y, w.depth};
  for (int c = 0; c < 3; ++c) points_->setItem(row, c, new QTableWidgetItem(QString::number(values[c], 'f', 0)));
}

void ModifyDialog::fillFrom(int first) {
  for (int row = 0; row < 4; ++row) {
    const std::size_t leg = static_cast<std::size_t>(first + row);
    if (leg < legs_.size()) setPoint(row, legs_[leg]);
    else
      for (int c = 0; c < 3; ++c) points_->setItem(row, c, new QTableWidgetItem(""));
  }
  count_->setValue(std::clamp(static_cast<int>(legs_.size()) - first, 1, 4));
}

void ModifyDialog::check() {
  ccl::Command c;
  c.code = ccl::Command::Code::ModifyPath;
  c.first_index = first_->value();
  for (int row = 0; row < count_->value(); ++row) {
    double values[3];
    for (int col = 0; col < 3; ++col) {
      const QTableWidgetItem* item = points_->item(row, col);
      const auto v = item ? parseReal(item->text().toStdString()) : std::nullopt;
      if (!v) {
        problem_->setText(QString("point %1: %2 is not a number").arg(row + 1).arg(points_->horizontalHeaderItem(col)->text()));
        return;
      }
      values[col] = *v;
    }
    const ccl::Waypoint w{values[0], values[1], values[2]};
    if (!ccl::fitsSlot(w)) {
      problem_->setText(QString("point %1: %2").arg(row + 1).arg(ccl::kSlotProblem));
      return;
    }
    c.waypoints.push_back(w);
  }
  command_ = c;
  accept();
}

}  // namespace starfish
