#include "ui/util/number_format.h"

namespace choros::ui {
namespace {

QLocale WithoutGroups(QLocale locale) {
  locale.setNumberOptions(locale.numberOptions() | QLocale::OmitGroupSeparator);
  return locale;
}

}  // namespace

QString FormatFixed(double value, int decimals, const QLocale& locale) {
  return WithoutGroups(locale).toString(value, 'f', decimals);
}

QString FormatSignificant(double value, int significant_digits, const QLocale& locale) {
  return WithoutGroups(locale).toString(value, 'g', significant_digits);
}

}  // namespace choros::ui
