#include "ui/views/transport_icons.h"

#include <QFile>
#include <QImageReader>
#include <QPainter>
#include <QPainterPath>
#include <QPixmap>

namespace choros::ui {
namespace {

const QColor kIconColor(0xd8, 0xd8, 0xdc);

QPainterPath Triangle(qreal x0, qreal x1, qreal top, qreal bottom) {
  QPainterPath path;
  path.moveTo(x0, top);
  path.lineTo(x1, (top + bottom) / 2);
  path.lineTo(x0, bottom);
  path.closeSubpath();
  return path;
}

// Paints `name` into a 24 x 24 design grid (the SVGs use the same grid).
void PaintShape(QPainter& painter, const QString& name) {
  painter.setPen(Qt::NoPen);
  painter.setBrush(kIconColor);
  if (name == QLatin1String("play")) {
    painter.drawPath(Triangle(7, 19, 5, 19));
  } else if (name == QLatin1String("pause")) {
    painter.drawRoundedRect(QRectF(6, 5, 4, 14), 1, 1);
    painter.drawRoundedRect(QRectF(14, 5, 4, 14), 1, 1);
  } else if (name == QLatin1String("to_start")) {
    painter.drawRect(QRectF(5, 6, 2.5, 12));
    painter.drawPath(Triangle(19, 8, 6, 18));
  } else if (name == QLatin1String("to_end")) {
    painter.drawRect(QRectF(16.5, 6, 2.5, 12));
    painter.drawPath(Triangle(5, 16, 6, 18));
  } else if (name == QLatin1String("step_back")) {
    painter.drawPath(Triangle(12, 4, 7, 17));
    painter.drawPath(Triangle(20, 12, 7, 17));
  } else if (name == QLatin1String("step_forward")) {
    painter.drawPath(Triangle(4, 12, 7, 17));
    painter.drawPath(Triangle(12, 20, 7, 17));
  } else if (name == QLatin1String("loop")) {
    painter.setBrush(Qt::NoBrush);
    painter.setPen(QPen(kIconColor, 2.2, Qt::SolidLine, Qt::RoundCap));
    painter.drawArc(QRectF(4, 6, 16, 12), 30 * 16, 300 * 16);
    painter.setPen(Qt::NoPen);
    painter.setBrush(kIconColor);
    QPainterPath arrow;
    arrow.moveTo(15.5, 3.5);
    arrow.lineTo(21, 7.5);
    arrow.lineTo(15, 10);
    arrow.closeSubpath();
    painter.drawPath(arrow);
  } else if (name == QLatin1String("open")) {
    QPainterPath folder;
    folder.moveTo(3, 6);
    folder.lineTo(9, 6);
    folder.lineTo(11, 8);
    folder.lineTo(21, 8);
    folder.lineTo(21, 19);
    folder.lineTo(3, 19);
    folder.closeSubpath();
    painter.drawPath(folder);
  } else if (name == QLatin1String("choros")) {
    // Three dancers holding hands on an arc: the circle dance.
    painter.setBrush(QColor(0x2b, 0x2d, 0x31));
    painter.drawRoundedRect(QRectF(0, 0, 24, 24), 5, 5);
    const QColor colors[] = {QColor(0x4d, 0x8f, 0xeb), QColor(0xd8, 0xd8, 0xdc),
                             QColor(0xf2, 0x8f, 0x38)};
    for (int i = 0; i < 3; ++i) {
      const qreal x = 6 + i * 6;
      const qreal y = i == 1 ? 6 : 8;
      painter.setBrush(colors[i]);
      painter.drawEllipse(QPointF(x, y), 2.2, 2.2);
      painter.setPen(QPen(colors[i], 2.0, Qt::SolidLine, Qt::RoundCap));
      painter.drawLine(QPointF(x, y + 3), QPointF(x, y + 10));
      painter.drawLine(QPointF(x, y + 10), QPointF(x - 2, y + 15));
      painter.drawLine(QPointF(x, y + 10), QPointF(x + 2, y + 15));
      painter.setPen(Qt::NoPen);
    }
    painter.setPen(QPen(QColor(0x5f, 0xcc, 0xd9), 1.6, Qt::SolidLine, Qt::RoundCap));
    painter.drawLine(QPointF(6, 12), QPointF(12, 10));
    painter.drawLine(QPointF(12, 10), QPointF(18, 12));
  }
}

QIcon PaintedIcon(const QString& name) {
  QIcon icon;
  for (const int size : {16, 24, 32, 48, 64}) {
    QPixmap pixmap(size, size);
    pixmap.fill(Qt::transparent);
    QPainter painter(&pixmap);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.scale(size / 24.0, size / 24.0);
    PaintShape(painter, name);
    painter.end();
    icon.addPixmap(pixmap);
  }
  return icon;
}

}  // namespace

QIcon TransportIcon(const QString& name) {
  static const bool svg = QImageReader::supportedImageFormats().contains("svg");
  const QString path = QStringLiteral(":/icons/%1.svg").arg(name);
  if (svg && QFile::exists(path)) return QIcon(path);
  return PaintedIcon(name);
}

}  // namespace choros::ui
