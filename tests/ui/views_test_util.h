// Helpers shared by the analysis-view tests: a dark palette like the editor's and screenshots.
#pragma once

#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QImage>
#include <QPalette>
#include <QStyleFactory>
#include <QWidget>
#include <string>

namespace choros::ui {

// Header-only: test_ui globs only *_test.cpp files.

// The editor's dark theme on one widget (the app-wide theme is set by main.cpp).

inline void ApplyDarkTheme(QWidget* widget) {
  QPalette pal;
  pal.setColor(QPalette::Window, QColor(45, 45, 48));
  pal.setColor(QPalette::WindowText, QColor(220, 220, 220));
  pal.setColor(QPalette::Base, QColor(30, 30, 32));
  pal.setColor(QPalette::AlternateBase, QColor(38, 38, 41));
  pal.setColor(QPalette::Text, QColor(220, 220, 220));
  pal.setColor(QPalette::Button, QColor(58, 58, 62));
  pal.setColor(QPalette::ButtonText, QColor(220, 220, 220));
  pal.setColor(QPalette::Highlight, QColor(80, 140, 210));
  pal.setColor(QPalette::HighlightedText, QColor(255, 255, 255));
  pal.setColor(QPalette::Mid, QColor(70, 70, 74));
  pal.setColor(QPalette::PlaceholderText, QColor(140, 140, 145));
  pal.setColor(QPalette::ToolTipBase, QColor(50, 50, 54));
  pal.setColor(QPalette::ToolTipText, QColor(230, 230, 230));
  widget->setStyle(QStyleFactory::create("Fusion"));
  widget->setPalette(pal);
}

// Grabs the widget, saves it as <CHOROS_TEST_OUTPUT_DIR or /tmp>/<name>.png and returns it.
inline QImage SaveScreenshot(QWidget* widget, const std::string& name) {
  QApplication::processEvents();
  const QImage image = widget->grab().toImage();
  const QString dir = qEnvironmentVariableIsSet("CHOROS_TEST_OUTPUT_DIR")
                          ? qEnvironmentVariable("CHOROS_TEST_OUTPUT_DIR")
                          : QStringLiteral("/tmp/choros_ui_screenshots");
  QDir().mkpath(dir);
  const QString path = dir + "/" + QString::fromStdString(name) + ".png";
  EXPECT_TRUE(image.save(path)) << path.toStdString();
  return image;
}

}  // namespace choros::ui
