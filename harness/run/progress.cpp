#include "harness/run/progress.h"

#include <unistd.h>

#include <fmt/format.h>

namespace demcheck {

bool is_terminal(std::FILE* stream) { return isatty(fileno(stream)) != 0; }

Progress::Progress(std::FILE* out, bool interactive, double period_seconds, double quiet_seconds)
    : out_(out), interactive_(interactive), period_(period_seconds), quiet_(quiet_seconds),
      start_(std::chrono::steady_clock::now()) {}

double Progress::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::expect(const std::string& code, std::size_t cases, double cost) {
  std::lock_guard<std::mutex> guard(lock_);
  if (!cases_.count(code)) order_.push_back(code);
  cases_[code].second += cases;
  cost_total_ += cost;
}

void Progress::done(const std::string& code, std::size_t cases, double cost) {
  std::lock_guard<std::mutex> guard(lock_);
  cases_[code].first += cases;
  cost_done_ += cost;
  const double now = elapsed();
  if (now < quiet_) return;
  // A terminal line is cheap to redraw: at most twice a second; plain lines every period.
  const double every = interactive_ ? 0.5 : period_;
  if (last_print_ < 0.0 || now - last_print_ >= every) print_locked(false);
}

void Progress::finish() {
  std::lock_guard<std::mutex> guard(lock_);
  if (printed_) print_locked(true);
}

std::string Progress::line() const {
  std::size_t done = 0, total = 0;
  std::string per_code;
  for (const std::string& code : order_) {
    const auto& [d, t] = cases_.at(code);
    done += d;
    total += t;
    per_code += fmt::format(" {} {}/{}", code, d, t);
  }
  const double now = elapsed();
  std::string eta = "";
  if (cost_done_ > 0.0 && cost_done_ < cost_total_)
    eta = fmt::format(", ~{:.0f} s left", now * (cost_total_ - cost_done_) / cost_done_);
  const double percent = total > 0 ? 100.0 * static_cast<double>(done) / static_cast<double>(total) : 100.0;
  return fmt::format("[{:4.0f} s] {}/{} cases ({:.0f}%){} |{}", now, done, total, percent, eta, per_code);
}

void Progress::print_locked(bool final_line) {
  last_print_ = elapsed();
  printed_ = true;
  const std::string text = line();
  if (interactive_)
    std::fprintf(out_, "\r\033[K%s%s", text.c_str(), final_line ? "\n" : "");
  else
    std::fprintf(out_, "progress: %s\n", text.c_str());
  std::fflush(out_);
}

}  // namespace demcheck
