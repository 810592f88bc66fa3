#include <cstdio>
#include <sstream>

#include "multigoal/comparison/sweep.h"

namespace multigoal::comparison {

std::string progressLine(const SweepProgress& p) {
  const std::size_t todo = p.total - p.skipped;
  const double rate = p.seconds > 0.0 ? static_cast<double>(p.done) / p.seconds : 0.0;
  constexpr int kWidth = 30;
  const double fraction =
      p.total == 0 ? 1.0 : static_cast<double>(p.skipped + p.done) / static_cast<double>(p.total);
  const int filled = static_cast<int>(fraction * kWidth);
  std::string bar = "[" + std::string(static_cast<std::size_t>(filled), '#') +
                    std::string(static_cast<std::size_t>(kWidth - filled), '.') + "] ";
  std::ostringstream s;
  s << bar << (p.skipped + p.done) << "/" << p.total << " runs";
  if (p.skipped > 0) s << " (" << p.skipped << " from before)";
  char rate_text[32];
  std::snprintf(rate_text, sizeof rate_text, "%.2f", rate);
  s << ", " << rate_text << " runs/s";
  if (rate > 0.0 && p.done < todo) {
    const auto left = static_cast<long long>(static_cast<double>(todo - p.done) / rate);
    s << ", about " << left / 60 << "m" << (left % 60 < 10 ? "0" : "") << left % 60 << "s left";
  }
  return s.str();
}

}  // namespace multigoal::comparison
