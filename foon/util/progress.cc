#include "foon/util/progress.h"

#include <unistd.h>

#include <cstdio>

namespace foon {

namespace {

/// 1234567 as "1,234,567": progress is read at a glance.
std::string grouped(std::size_t n) {
  // (Built by appending: GCC 12 warns falsely, -Wrestrict, on string::insert here.)
  const std::string digits = std::to_string(n);
  std::string out;
  out.reserve(digits.size() + digits.size() / 3);
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

/// Bytes as megabytes with one decimal ("2.4").
std::string megabytes(double bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", bytes / (1 << 20));
  return text;
}

}  // namespace

Progress::Progress(std::string tool, std::string what, std::size_t total, bool enabled)
    : tool_(std::move(tool)),
      what_(std::move(what)),
      total_(total),
      enabled_(enabled),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

Progress::~Progress() {
  if (drawn_) std::fputs("\r\033[K", stderr);  // the line goes, the diagnostics follow
}

bool Progress::on_terminal() {
  return isatty(STDERR_FILENO) == 1;
}

std::string Progress::line(std::size_t done, std::size_t units, double seconds) const {
  const bool bytes = what_ == "bytes";
  std::string text = tool_ + ": ";
  text += bytes
              ? "reading " + megabytes(static_cast<double>(done)) + "/" + megabytes(static_cast<double>(total_)) + " MB"
              : grouped(done) + "/" + grouped(total_) + " " + what_;
  if (total_ > 0) text += " (" + std::to_string(done * 100 / total_) + "%)";
  text += ", " + grouped(units) + " units";
  if (seconds > 0) {
    const double rate = static_cast<double>(done) / seconds;
    text += ", " + (bytes ? megabytes(rate) + " MB/s" : grouped(static_cast<std::size_t>(rate)) + " " + what_ + "/s");
  }
  return text;
}

void Progress::update(std::size_t done, std::size_t units) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && now - last_ < std::chrono::milliseconds(100) && done < total_) return;
  last_ = now;
  drawn_ = true;
  const double seconds = std::chrono::duration<double>(now - start_).count();
  std::fputs(("\r" + line(done, units, seconds) + "\033[K").c_str(), stderr);
  std::fflush(stderr);
}

ProgressReport Progress::report() {
  if (!enabled_) return {};
  return [this](std::size_t done, std::size_t units) { update(done, units); };
}

}  // namespace foon
