#pragma once
// The benchmark runner behind `biosketch bench`: named steps, each run several times on
// bundled inputs, reported as median and spread. Benchmarks report; tests never assert
// wall-clock times.
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace bs::bench {

struct Step {
  std::string name;         // e.g. "vessel creation"
  std::string description;  // what is measured, on which input
  // Prepares the input once and returns the body to time. Keeping set-up out of the
  // timed body means the figure is the step itself, not file loading.
  std::function<std::function<void()>()> prepare;
  int runs = 9;
  // Optional: what the runs produced that the times depend on (e.g. "27116 triangles"),
  // asked for after the last run and printed with the times.
  std::function<std::string()> note{};
};

struct StepResult {
  std::string name;
  std::string note;
  std::vector<double> ms;  // one per run, in run order
  double median_ms = 0, min_ms = 0, max_ms = 0, p25_ms = 0, p75_ms = 0, p95_ms = 0;
};

class Registry {
public:
  void add(Step step) { m_steps.push_back(std::move(step)); }
  const std::vector<Step>& steps() const { return m_steps; }

private:
  std::vector<Step> m_steps;
};

StepResult run_step(const Step& step, int runs_override = 0);
void print_text(std::ostream& out, const std::vector<StepResult>& results);
// {"steps":{"NAME":{"median_ms":…,"runs":…,"min_ms":…,"max_ms":…,"p25_ms":…,"p75_ms":…,"p95_ms":…}}},
// with "note":"…" after p95_ms for a step that has one.
void print_json(std::ostream& out, const std::vector<StepResult>& results);

// The steps that need no GL: registered by every build, the core-only one included.
void register_core_steps(Registry& registry);

// Parses `bench [--json] [--runs N] [--filter TEXT]` (args exclude "bench") and runs the
// registry. Returns the process exit status.
int main(Registry& registry, const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace bs::bench
