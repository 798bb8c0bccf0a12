// locosim — fuzz target: sweep file text → loadSweepDefinitionText and expandSweep
// (src/studies/sweep_definition.h). The name places the text in configs/sweeps/, so a `base`
// such as ../acceleration_comparison.yaml resolves to the real config. Sweeps of more than
// 2 000 points are read but not expanded (expansion is linear in the points; the reading is
// what the fuzzer explores).
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_common.h"
#include "studies/sweep_definition.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  static const std::string name = std::string(LOCOSIM_SOURCE_DIR) + "/configs/sweeps/fuzz_input.yaml";
  return locosim::fuzz::expectOnlyConfigErrors([&] {
    const locosim::SweepDefinition sweep = locosim::loadSweepDefinitionText(text, name);
    if (sweep.pointCount() <= 2000) (void)locosim::expandSweep(sweep);
  });
}
