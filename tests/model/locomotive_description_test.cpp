// Tests of the locomotive description: the default model's numbers and numbering, and the
// rejection of malformed models with a message naming the element.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/errors.h"
#include "support/scenario_runs.h"
#include "model/locomotive_description.h"

namespace locosim {
namespace {

const std::string kModels = std::string(LOCOSIM_SOURCE_DIR) + "/models/";

using test::readFile;

/// Writes a copy of the default model with one replacement in the YAML (`yaml_from` → `yaml_to`)
/// or in the URDF, and returns the error message of loading it ("" if it loads).
std::string errorOfVariant(const std::string& yaml_from, const std::string& yaml_to, const std::string& urdf_from = "",
                           const std::string& urdf_to = "") {
  const auto dir = std::filesystem::temp_directory_path() / "locosim_model_variant";
  std::filesystem::create_directories(dir);
  std::string yaml = readFile(kModels + "coco_locomotive.yaml"), urdf = readFile(kModels + "coco_locomotive.urdf");
  if (!yaml_from.empty()) {
    const auto at = yaml.find(yaml_from);
    EXPECT_NE(at, std::string::npos) << yaml_from;
    if (at != std::string::npos) yaml.replace(at, yaml_from.size(), yaml_to);
  }
  if (!urdf_from.empty()) {
    const auto at = urdf.find(urdf_from);
    EXPECT_NE(at, std::string::npos) << urdf_from;
    if (at != std::string::npos) urdf.replace(at, urdf_from.size(), urdf_to);
  }
  std::ofstream((dir / "coco_locomotive.yaml").string()) << yaml;
  std::ofstream((dir / "coco_locomotive.urdf").string()) << urdf;
  try {
    LocomotiveDescription::load((dir / "coco_locomotive.yaml").string());
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(LocomotiveDescription, DefaultModelIsTheReferenceLocomotive) {
  const LocomotiveDescription d = LocomotiveDescription::load(kModels + "coco_locomotive.yaml");
  EXPECT_NEAR(d.totalMass_kg(), 134000.0, 1e-6);  // SPEC §6
  EXPECT_DOUBLE_EQ(d.wheelRadius_m(), 0.5335);
  const std::vector<double> x = d.axleX_m();
  ASSERT_EQ(x.size(), 6u);
  const double expected[] = {8.65, 6.75, 4.85, -4.85, -6.75, -8.65};
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(x[i], expected[i], 1e-12) << "axle " << i + 1;
  EXPECT_EQ(d.bodies()[LocomotiveDescription::wheelsetBody(0)].link, "wheelset_1");
  EXPECT_EQ(d.bogieOfAxle(0), 0);
  EXPECT_EQ(d.bogieOfAxle(5), 1);
  EXPECT_DOUBLE_EQ(d.coupler().point.z, 0.875);
  EXPECT_DOUBLE_EQ(d.bodies()[LocomotiveDescription::wheelsetBody(2)].inertia[1], 1351.0);
}

TEST(LocomotiveDescription, AxleNumberingFollowsPositionNotNames) {
  // Swap the names of the leading and trailing wheelsets everywhere: axle 1 is still the leading one.
  std::string yaml = readFile(kModels + "coco_locomotive.yaml"), urdf = readFile(kModels + "coco_locomotive.urdf");
  auto swap = [](std::string& text) {
    for (auto [a, b] : {std::pair{"wheelset_1", "TMP"}, std::pair{"wheelset_6", "wheelset_1"}, std::pair{"TMP", "wheelset_6"}}) {
      for (std::size_t at = text.find(a); at != std::string::npos; at = text.find(a, at + 1)) text.replace(at, std::string(a).size(), b);
    }
  };
  swap(yaml);
  swap(urdf);
  const auto dir = std::filesystem::temp_directory_path() / "locosim_model_swapped";
  std::filesystem::create_directories(dir);
  std::ofstream((dir / "coco_locomotive.yaml").string()) << yaml;
  std::ofstream((dir / "coco_locomotive.urdf").string()) << urdf;
  const LocomotiveDescription d = LocomotiveDescription::load((dir / "coco_locomotive.yaml").string());
  EXPECT_EQ(d.bodies()[LocomotiveDescription::wheelsetBody(0)].link, "wheelset_6");
  EXPECT_NEAR(d.axleX_m()[0], 8.65, 1e-12);
}

TEST(LocomotiveDescription, MalformedModelsAreRejectedNamingTheElement) {
  EXPECT_NE(errorOfVariant("    wheelset_4: bogie_rear", "    wheelset_4: bogie_middle").find(
                "primary_suspension.wheelsets.wheelset_4 = 'bogie_middle': names no link of"), std::string::npos);
  EXPECT_NE(errorOfVariant("", "", "<mass value=\"16350\"/>", "<mass value=\"-5\"/>").find("link 'bogie_front': mass = -5"),
            std::string::npos);
  EXPECT_NE(errorOfVariant("", "", "iyy=\"3.0e6\"", "iyy=\"-3.0e6\"").find("link 'carbody': inertia"), std::string::npos);
  EXPECT_NE(errorOfVariant("  - {carbody: carbody, bogie: bogie_front,", "  - {carbody: carbody, bogie: bogie_frnt,")
                .find("traction_rods[0].bogie = 'bogie_frnt': names no link of"), std::string::npos);
  EXPECT_NE(errorOfVariant("  height_m: 0.875", "  height_m: 8.75").find("coupler.height_m = '8.75': is out of range"),
            std::string::npos);
  EXPECT_NE(errorOfVariant("    wheelset_6: -0.95", "").find("motors.nose must give all six wheelsets"), std::string::npos);
  EXPECT_NE(errorOfVariant("urdf: coco_locomotive.urdf", "urdf: missing.urdf").find("missing.urdf: no such URDF file"),
            std::string::npos);
}

}  // namespace
}  // namespace locosim
