// A signal as a scenario writes it (set-point, disturbance, noise): parsed, then asked
// for what the engine asks of it (values, breakpoints, impulses, whether it is a step).
// The first byte chooses a continuous plant or a discrete one (a sample period).
#include <vector>

#include "assembly/yaml_document.hpp"
#include "cosim/assembly/signal_parser.hpp"
#include "fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::optional<double> period_s =
      data[0] % 2 == 0 ? std::nullopt : std::optional<double>(0.1);
  const std::string text = cosim::fuzz::as_text(data + 1, size - 1);
  cosim::fuzz::refusing_bad_input([&] {
    const cosim::ParameterNode node = cosim::parse_yaml_text(text, "fuzz.yaml");
    constexpr double kHorizon_s = 10.0;
    cosim::SignalReading reading;
    reading.file = "fuzz.yaml";
    reading.duration_s = kHorizon_s;
    reading.discrete_period_s = period_s;
    const cosim::SignalPtr signal = cosim::parse_signal(node, "setpoint", reading);
    std::vector<cosim::Breakpoint> breakpoints;
    signal->append_breakpoints(kHorizon_s, breakpoints);
    std::vector<cosim::Impulse> impulses;
    signal->append_impulses(kHorizon_s, impulses);
    for (const double t_s : {0.0, 0.05, 1.0, kHorizon_s}) (void)signal->value(t_s);
    (void)cosim::is_step(*signal, 0.0, kHorizon_s);
  });
  return 0;
}
