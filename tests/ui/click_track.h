// A click track for the music tests: a 16-bit PCM mono WAV, written by hand, with a short decaying
// noise burst on every beat of a known tempo, so the tracked tempo and beats have a ground truth.
#pragma once

#include <QByteArray>
#include <QFile>
#include <QString>
#include <QtEndian>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace choros::ui::test {

struct ClickTrack {
  double bpm = 120.0;
  double first_click_s = 0.5;
  double duration_s = 20.0;
  int sample_rate_hz = 44100;

  [[nodiscard]] std::vector<double> ClickTimes() const {
    std::vector<double> times;
    for (double t = first_click_s; t < duration_s - 0.05; t += 60.0 / bpm) times.push_back(t);
    return times;
  }

  [[nodiscard]] std::vector<float> Samples() const {
    std::vector<float> samples(static_cast<size_t>(duration_s * sample_rate_hz), 0.0F);
    std::uint32_t seed = 12345;
    const int burst = sample_rate_hz / 50;  // 20 ms
    for (const double t : ClickTimes()) {
      const auto start = static_cast<size_t>(std::lround(t * sample_rate_hz));
      for (int i = 0; i < burst && start + static_cast<size_t>(i) < samples.size(); ++i) {
        seed = seed * 1664525U + 1013904223U;
        const double noise = static_cast<double>(seed >> 8) / static_cast<double>(1U << 24) - 0.5;
        const double envelope = std::exp(-static_cast<double>(i) / (0.004 * sample_rate_hz));
        samples[start + static_cast<size_t>(i)] = static_cast<float>(1.6 * noise * envelope);
      }
    }
    return samples;
  }

  // Writes the WAV; false when the file cannot be written.
  [[nodiscard]] bool Write(const QString& path) const {
    const std::vector<float> samples = Samples();
    QByteArray data;
    data.reserve(static_cast<qsizetype>(samples.size() * 2));
    for (const float s : samples) {
      const auto v = static_cast<std::int16_t>(std::lround(std::clamp(s, -1.0F, 1.0F) * 32767.0F));
      const std::uint16_t u = qToLittleEndian(static_cast<std::uint16_t>(v));
      data.append(reinterpret_cast<const char*>(&u), 2);
    }
    auto u32 = [](std::uint32_t v) {
      const std::uint32_t le = qToLittleEndian(v);
      return QByteArray(reinterpret_cast<const char*>(&le), 4);
    };
    auto u16 = [](std::uint16_t v) {
      const std::uint16_t le = qToLittleEndian(v);
      return QByteArray(reinterpret_cast<const char*>(&le), 2);
    };
    QByteArray wav = "RIFF" + u32(static_cast<std::uint32_t>(36 + data.size())) + "WAVE";
    wav += "fmt " + u32(16) + u16(1) + u16(1) + u32(static_cast<std::uint32_t>(sample_rate_hz)) +
           u32(static_cast<std::uint32_t>(sample_rate_hz * 2)) + u16(2) + u16(16);
    wav += "data" + u32(static_cast<std::uint32_t>(data.size())) + data;
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate)) return false;
    return file.write(wav) == wav.size();
  }
};

}  // namespace choros::ui::test
