// Numbers as the interface shows them: in the default QLocale, which follows the interface language
// (ui/controllers/language.h switches it), so a Greek editor writes "1,60 s" like its spin boxes.
// Files, JSON and the command line keep the C locale and do not use these.
//
// Group separators are left out, as in the spin boxes: "1234,5", not "1.234,5" (Greek groups with
// a dot, which would read as a decimal point next to English-formatted files).
#pragma once

#include <QLocale>
#include <QString>

namespace choros::ui {

// `value` with exactly `decimals` digits after the separator (like QString::number(v, 'f', d)).
QString FormatFixed(double value, int decimals, const QLocale& locale = QLocale());

// `value` with at most `significant_digits` significant digits, trailing zeros dropped (like
// QString::number(v, 'g', n)): 30 fps, 29,97 fps, 0,5×.
QString FormatSignificant(double value, int significant_digits, const QLocale& locale = QLocale());

}  // namespace choros::ui
