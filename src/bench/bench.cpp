#include "bench/bench.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ostream>
#include <string>

namespace bs::bench {

namespace {

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  if (v.empty()) return 0;
  const double pos = q * double(v.size() - 1);
  const size_t i = size_t(pos);
  const double f = pos - double(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

std::string json_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) continue;
    out += c;
  }
  return out;
}

std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  return buf;
}

}  // namespace

StepResult run_step(const Step& step, int runs_override) {
  StepResult r;
  r.name = step.name;
  const int runs = runs_override > 0 ? runs_override : step.runs;
  auto body = step.prepare();
  body();  // warm-up: first-touch allocations and caches are not the step's cost
  for (int i = 0; i < runs; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    body();
    const auto t1 = std::chrono::steady_clock::now();
    r.ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  r.median_ms = quantile(r.ms, 0.5);
  r.p25_ms = quantile(r.ms, 0.25);
  r.p75_ms = quantile(r.ms, 0.75);
  r.p95_ms = quantile(r.ms, 0.95);  // the frame-time goals are stated at p95 (DESIGN §4)
  r.min_ms = *std::min_element(r.ms.begin(), r.ms.end());
  r.max_ms = *std::max_element(r.ms.begin(), r.ms.end());
  if (step.note) r.note = step.note();
  return r;
}

void print_text(std::ostream& out, const std::vector<StepResult>& results) {
  out << "step                                 median ms    p25..p75 ms        min..max ms      p95 ms  runs\n";
  for (const auto& r : results) {
    char line[256];
    std::snprintf(line, sizeof line, "%-36s %9.3f  %8.3f..%-8.3f  %8.3f..%-8.3f %8.3f %4zu", r.name.c_str(),
                  r.median_ms, r.p25_ms, r.p75_ms, r.min_ms, r.max_ms, r.p95_ms, r.ms.size());
    out << line;
    if (!r.note.empty()) out << "  " << r.note;
    out << '\n';
  }
}

void print_json(std::ostream& out, const std::vector<StepResult>& results) {
  out << "{\"steps\":{";
  for (size_t i = 0; i < results.size(); ++i) {
    const auto& r = results[i];
    if (i) out << ',';
    out << '"' << json_escape(r.name) << "\":{\"median_ms\":" << fmt(r.median_ms) << ",\"runs\":" << r.ms.size()
        << ",\"min_ms\":" << fmt(r.min_ms) << ",\"max_ms\":" << fmt(r.max_ms) << ",\"p25_ms\":" << fmt(r.p25_ms)
        << ",\"p75_ms\":" << fmt(r.p75_ms) << ",\"p95_ms\":" << fmt(r.p95_ms);
    if (!r.note.empty()) out << ",\"note\":\"" << json_escape(r.note) << '"';
    out << '}';
  }
  out << "}}\n";
}

int main(Registry& registry, const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  bool json = false;
  int runs = 0;
  std::string filter;
  for (size_t i = 0; i < args.size(); ++i) {
    const auto& a = args[i];
    if (a == "--json") {
      json = true;
    } else if (a == "--runs" && i + 1 < args.size()) {
      try {
        runs = std::stoi(args[++i]);
      } catch (...) {
        runs = -1;
      }
      if (runs <= 0 || runs > 1000) {
        err << "biosketch bench: --runs takes a whole number from 1 to 1000\n";
        return 2;
      }
    } else if (a == "--filter" && i + 1 < args.size()) {
      filter = args[++i];
    } else if (a == "--list") {
      for (const auto& s : registry.steps()) out << s.name << "\t" << s.description << "\n";
      return 0;
    } else {
      err << "biosketch bench: unknown option '" << a << "' (options: --json, --runs N, --filter TEXT, --list)\n";
      return 2;
    }
  }
  std::vector<StepResult> results;
  for (const auto& s : registry.steps()) {
    if (!filter.empty() && s.name.find(filter) == std::string::npos) continue;
    if (!json) err << "bench: " << s.name << " ...\n";
    results.push_back(run_step(s, runs));
  }
  if (json)
    print_json(out, results);
  else
    print_text(out, results);
  return 0;
}

}  // namespace bs::bench
