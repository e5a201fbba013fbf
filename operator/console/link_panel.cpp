#include "link_panel.hpp"

#include <QFontDatabase>
#include <QFontMetrics>
#include <QHeaderView>
#include <QLabel>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>

#include "ccl/json.hpp"

namespace starfish {
namespace {

QTableWidget* table(const QStringList& headers) {
  auto* t = new QTableWidget(0, headers.size());
  t->setHorizontalHeaderLabels(headers);
  t->horizontalHeader()->setStretchLastSection(true);
  t->verticalHeader()->hide();
  t->setEditTriggers(QAbstractItemView::NoEditTriggers);
  t->setSelectionBehavior(QAbstractItemView::SelectRows);
  return t;
}

void setRow(QTableWidget& t, int row, const QStringList& cells) {
  for (int c = 0; c < cells.size(); ++c) t.setItem(row, c, new QTableWidgetItem(cells[c]));
}

QString seconds(std::optional<TimeUs> t) { return t ? QString::number(toSeconds(*t), 'f', 1) : "-"; }

QString decoded(const OperatorLink::LinkFrame& f) {
  if (!f.problem.empty()) return QString::fromStdString("refused: " + f.problem);
  const auto json = ccl::toJson(f.data);
  if (const auto* j = std::get_if<nlohmann::json>(&json)) return QString::fromStdString(j->dump());
  return QString::fromStdString("undecodable: " + std::get<ccl::DecodeError>(json).str());
}

}  // namespace

LinkPanel::LinkPanel(QWidget* parent) : QWidget(parent) {
  frames_ = table({"time (s)", "", "hex", "decoded"});
  frames_->setObjectName("link_frames");
  commands_ = table({"ID", "command", "state", "sends", "queued (s)", "last sent (s)", "answered (s)", "reason"});
  commands_->setObjectName("link_commands");
  statistics_ = new QLabel("no modem statistics yet");
  statistics_->setObjectName("link_statistics");
  // A frame's 32 bytes in full, in a fixed-width font, so frames line up byte by byte.
  frames_->setColumnWidth(0, 80);
  frames_->setColumnWidth(1, 70);
  frames_->setColumnWidth(2, QFontMetrics(QFontDatabase::systemFont(QFontDatabase::FixedFont)).horizontalAdvance(QString(64, '0')) + 16);
  auto* splitter = new QSplitter(Qt::Vertical);
  splitter->addWidget(frames_);
  splitter->addWidget(commands_);
  splitter->setStretchFactor(0, 3);
  splitter->setStretchFactor(1, 1);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(statistics_);
  layout->addWidget(splitter);
}

void LinkPanel::refresh(const OperatorLink& link, const ConsoleHistory& history) {
  // Frames: the newest first, appended as they come (the history keeps the newest thousand).
  const auto& frames = history.frames();
  if (history.framesSeen() != frames_shown_) {
    frames_->setRowCount(static_cast<int>(frames.size()));
    int row = 0;
    for (auto f = frames.rbegin(); f != frames.rend(); ++f, ++row) {
      setRow(*frames_, row, {QString::number(toSeconds(f->at), 'f', 1), f->received ? "⟵ in" : "⟶ out",
                             QString::fromStdString(ccl::toHex(f->data)), decoded(*f)});
      frames_->item(row, 2)->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
      if (!f->problem.empty()) frames_->item(row, 3)->setForeground(Qt::red);
    }
    frames_shown_ = history.framesSeen();
  }
  const auto& entries = link.commands().entries();
  commands_->setRowCount(static_cast<int>(entries.size()));
  int row = 0;
  for (auto e = entries.rbegin(); e != entries.rend(); ++e, ++row)
    setRow(*commands_, row, {QString::number(e->id), ccl::nameOf(e->command.code), nameOf(e->outcome), QString::number(e->sends),
                             seconds(e->queued), seconds(e->last_sent), seconds(e->answered), QString::fromStdString(e->reason)});
  QString text = QString("operator: %1 frames sent, %2 received, %3 refused")
                     .arg(link.framesSent()).arg(history.framesReceived()).arg(history.framesRefused());
  if (const auto& m = link.modemStats())
    text += QString("   ·   modem %1: sent %2, heard %3, lost %4 to noise, %5 to collisions, %6 while sending; last SNR %7 dB; range %8 m")
                .arg(m->address).arg(m->frames_sent).arg(m->frames_received).arg(m->lost_noise).arg(m->lost_collision)
                .arg(m->lost_half_duplex).arg(std::isfinite(m->last_snr_db) ? QString::number(m->last_snr_db, 'f', 1) : "-")
                .arg(std::isfinite(m->range_m) ? QString::number(m->range_m, 'f', 0) : "-");
  statistics_->setText(text);
}

}  // namespace starfish
