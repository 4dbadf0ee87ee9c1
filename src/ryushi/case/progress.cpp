#include "ryushi/case/progress.hpp"

#include <fmt/format.h>

#include <cmath>
#include <ostream>

namespace ryushi::cases {

ProgressLine::ProgressLine(std::ostream& out, Real end_time, bool enabled, bool terminal)
    : out_(out), end_time_(end_time), enabled_(enabled), terminal_(terminal) {}

double ProgressLine::elapsed() const { return clock_.seconds(); }

std::string ProgressLine::format_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  if (s < 60) return fmt::format("{:.1f} s", s);
  const long t = std::lround(s);
  if (t < 3600) return fmt::format("{} min {:02d} s", t / 60, static_cast<int>(t % 60));
  return fmt::format("{} h {:02d} min", t / 3600, static_cast<int>((t % 3600) / 60));
}

void ProgressLine::update(long step, Real time, const std::string& note) {
  if (!enabled_) return;
  const double now = elapsed();
  const double every = terminal_ ? 0.2 : 5.0;
  if (now - last_print_ < every) return;
  last_print_ = now;
  print(step, time, false, note);
}

void ProgressLine::finish(long step, Real time) {
  if (!enabled_) return;
  print(step, time, true);
}

void ProgressLine::print(long step, Real time, bool final, const std::string& note) {
  const double wall = elapsed();
  std::string eta = "?";
  if (final) {
    eta = "done";
  } else if (time > 0 && end_time_ > time) {
    eta = format_duration(wall * (end_time_ - time) / time);
  }
  const double percent = end_time_ > 0 ? 100.0 * time / end_time_ : 100.0;
  std::string line = fmt::format("step {:>7}  t = {:.4g} s / {:.4g} s ({:5.1f} %)  wall {}  ETA {}",
                                 step, time, end_time_, percent, format_duration(wall), eta);
  if (!note.empty()) line += "  " + note;
  if (terminal_) {
    out_ << '\r' << line << "\x1b[K";
    if (final) out_ << '\n';
  } else {
    out_ << line << '\n';
  }
  out_.flush();
}

}  // namespace ryushi::cases
