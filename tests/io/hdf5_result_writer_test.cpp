// Tests of the HDF5 result writer: layout, units, values read back with the HDF5 library,
// and no complete-looking file after a failed run.
#include <gtest/gtest.h>
#include <unistd.h>

#include <H5Cpp.h>
#include <H5DSpublic.h>

#include <atomic>
#include <filesystem>
#include <thread>
#include <string>
#include <vector>

#include "core/errors.h"
#include "io/hdf5_result_writer.h"

namespace locosim {
namespace {

std::string readStringAttribute(const H5::H5Object& object, const std::string& name) {
  H5::Attribute attribute = object.openAttribute(name);
  std::string value;
  attribute.read(attribute.getStrType(), value);
  return value;
}

ChannelLayout smallLayout() {
  ChannelLayout layout;
  layout.addCoordinate(axleCoordinate(3));
  layout.add({"/time", "s", "simulated time"});
  layout.add({"/axles/creep", "axle", 3, "1", "creep"});
  layout.add({"/control/active", "axle", 3, "1", "flags", ChannelType::UInt8});
  return layout;
}

std::string temporaryName(const std::string& stem) {
  return (std::filesystem::temp_directory_path() / (stem + "_" + std::to_string(::getpid()) + ".h5")).string();
}

/// A layout with series, tables over numbered and labelled dimensions, flags and a nested group.
ChannelLayout richLayout() {
  ChannelLayout layout;
  layout.addCoordinate(axleCoordinate(2));
  layout.addCoordinate(wheelCoordinate(2));
  layout.add({"/time", "s", "simulated time"});
  layout.add({"/vehicle/speed", "m/s", "speed"});
  layout.add({"/axles/creep", "axle", 2, "1", "creep"});
  layout.add({"/wheels/normal_load", "wheel", 4, "N", "wheel load"});
  layout.add(ChannelSpec("/friction/condition", "1", "condition index", ChannelType::Int32).flags({"dry", "wet leaves"}));
  layout.add({"/bodies/carbody/x", "m", "position"});
  return layout;  // row: time, speed, creep×2, load×4, condition, x = 10 values
}

/// Row r of richLayout(): every value distinct and a function of r.
std::vector<double> richRow(int r) {
  return {r * 0.001, 10.0 + r, 0.01 * r, 0.02 * r, 1000.0 + r, 2000.0 + r, 3000.0 + r, 4000.0 + r, double(r % 2),
          5.0 * r};
}

std::vector<double> readDoubles(const H5::DataSet& dataset) {
  const hssize_t n = dataset.getSpace().getSimpleExtentNpoints();
  std::vector<double> values(static_cast<std::size_t>(n));
  dataset.read(values.data(), H5::PredType::NATIVE_DOUBLE);
  return values;
}

bool attached(const H5::DataSet& dataset, const H5::DataSet& scale, unsigned dimension) {
  return H5DSis_attached(dataset.getId(), scale.getId(), dimension) > 0;
}

std::string scaleName(const H5::DataSet& scale) {
  char name[64] = {0};
  H5DSget_scale_name(scale.getId(), name, sizeof name);
  return name;
}

TEST(Hdf5ResultWriter, WritesChunkedDatasetsWithUnitsAndRenamesOnCommit) {
  const std::string path = (std::filesystem::temp_directory_path() / ("locosim_writer_test_" + std::to_string(::getpid()) + ".h5")).string();
  std::filesystem::remove(path);
  const int rows = 10;  // more than one block of 4 rows, with a partial last block
  {
    Hdf5ResultWriter writer(path, 4);
    writer.begin(smallLayout());
    for (int r = 0; r < rows; ++r) {
      const double row[7] = {r * 0.001, r + 0.1, r + 0.2, r + 0.3, double(r % 2), 1.0, 0.0};
      writer.appendRow(row);
    }
    writer.setAttribute("/", "config", std::string(70000, 'x'));  // longer than a compact attribute
    writer.setAttribute("/model", "axle_x", {1.0, 2.0, 3.0}, "m");
    EXPECT_TRUE(std::filesystem::exists(writer.temporaryPath()));
    EXPECT_FALSE(std::filesystem::exists(path));
    writer.commit();
    EXPECT_FALSE(std::filesystem::exists(writer.temporaryPath()));
  }
  ASSERT_TRUE(std::filesystem::exists(path));
  H5::H5File file(path, H5F_ACC_RDONLY);
  H5::DataSet time = file.openDataSet("/time");
  hsize_t dims[2] = {0, 0};
  time.getSpace().getSimpleExtentDims(dims);
  EXPECT_EQ(dims[0], static_cast<hsize_t>(rows));
  EXPECT_EQ(readStringAttribute(time, "units"), "s");
  H5::DataSet creep = file.openDataSet("/axles/creep");
  ASSERT_EQ(creep.getSpace().getSimpleExtentNdims(), 2);
  creep.getSpace().getSimpleExtentDims(dims);
  EXPECT_EQ(dims[0], static_cast<hsize_t>(rows));
  EXPECT_EQ(dims[1], 3u);
  std::vector<double> values(rows * 3);
  creep.read(values.data(), H5::PredType::NATIVE_DOUBLE);
  for (int r = 0; r < rows; ++r)
    for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(values[r * 3 + k], r + 0.1 * (k + 1));
  H5::DataSet active = file.openDataSet("/control/active");
  EXPECT_EQ(active.getDataType().getSize(), 1u);
  std::vector<unsigned char> flags(rows * 3);
  active.read(flags.data(), H5::PredType::NATIVE_UINT8);
  EXPECT_EQ(flags[3], 1);
  EXPECT_EQ(flags[5], 0);
  EXPECT_EQ(readStringAttribute(file.openGroup("/"), "config").size(), 70000u);
  H5::Attribute axle_x = file.openGroup("/model").openAttribute("axle_x");
  std::vector<double> x(3);
  axle_x.read(H5::PredType::NATIVE_DOUBLE, x.data());
  EXPECT_DOUBLE_EQ(x[2], 3.0);
  EXPECT_EQ(readStringAttribute(file.openGroup("/model"), "axle_x_units"), "m");
  file.close();
  std::filesystem::remove(path);
}

TEST(Hdf5ResultWriter, LeavesNothingWhenNotCommitted) {
  const std::string path = (std::filesystem::temp_directory_path() / ("locosim_writer_abort_" + std::to_string(::getpid()) + ".h5")).string();
  std::filesystem::remove(path);
  std::string temporary;
  {
    Hdf5ResultWriter writer(path, 4);
    temporary = writer.temporaryPath();
    writer.begin(smallLayout());
    const double row[7] = {0, 1, 2, 3, 1, 1, 1};
    for (int r = 0; r < 9; ++r) writer.appendRow(row);
  }  // destroyed without commit: the run failed
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(temporary));
}

TEST(Hdf5ResultWriter, WritersInParallelThreadsProduceCompleteFiles) {
  // locosim compare runs variants in threads; HDF5's C++ API is not supported from several
  // threads, so the writer serializes every library call. Four writers at once must all
  // produce their complete file.
  const auto dir = std::filesystem::temp_directory_path();
  const int rows = 5000;
  std::vector<std::thread> threads;
  for (int w = 0; w < 4; ++w)
    threads.emplace_back([&, w] {
      Hdf5ResultWriter writer((dir / ("locosim_parallel_" + std::to_string(w) + ".h5")).string(), 64);
      writer.begin(smallLayout());
      for (int r = 0; r < rows; ++r) {
        const double row[7] = {double(r), double(w), 0, 0, 1, 0, 1};
        writer.appendRow(row);
      }
      writer.setAttribute("/", "writer", std::to_string(w));
      writer.commit();
    });
  for (auto& t : threads) t.join();
  for (int w = 0; w < 4; ++w) {
    const std::string path = (dir / ("locosim_parallel_" + std::to_string(w) + ".h5")).string();
    H5::H5File file(path, H5F_ACC_RDONLY);
    H5::DataSet creep = file.openDataSet("/axles/creep");
    hsize_t dims[2] = {0, 0};
    creep.getSpace().getSimpleExtentDims(dims);
    EXPECT_EQ(dims[0], static_cast<hsize_t>(rows)) << path;
    std::vector<double> values(rows * 3);
    creep.read(values.data(), H5::PredType::NATIVE_DOUBLE);
    EXPECT_DOUBLE_EQ(values[3 * (rows - 1)], double(w)) << path;
    EXPECT_EQ(readStringAttribute(file.openGroup("/"), "writer"), std::to_string(w));
    file.close();
    std::filesystem::remove(path);
  }
}

TEST(Hdf5ResultWriter, EncodingOnTheRunsThreadWritesTheSameValues) {
  // Background encoding off, switched on and off while the rows come, and on: every file holds
  // every row's values, whichever thread encoded them.
  const int rows = 2003;  // many blocks of 16 rows and a partial last one
  const ChannelLayout layout = richLayout();
  for (int mode = 0; mode < 3; ++mode) {
    const std::string path = temporaryName("locosim_writer_encoding_" + std::to_string(mode));
    std::atomic<bool> allowed{mode == 2};
    {
      Hdf5ResultWriter writer(path, 16);
      writer.setBackgroundEncoding(&allowed);
      writer.begin(layout);
      for (int r = 0; r < rows; ++r) {
        if (mode == 1 && r % 300 == 0) allowed = !allowed;
        writer.appendRow(richRow(r).data());
      }
      writer.commit();
    }
    H5::H5File file(path, H5F_ACC_RDONLY);
    const std::vector<double> speed = readDoubles(file.openDataSet("/vehicle/speed"));
    const std::vector<double> load = readDoubles(file.openDataSet("/wheels/normal_load"));
    ASSERT_EQ(speed.size(), static_cast<std::size_t>(rows)) << "mode " << mode;
    ASSERT_EQ(load.size(), static_cast<std::size_t>(4 * rows)) << "mode " << mode;
    for (int r = 0; r < rows; ++r) {
      ASSERT_EQ(speed[r], 10.0 + r) << "mode " << mode << ", row " << r;
      ASSERT_EQ(load[4 * r + 3], 4000.0 + r) << "mode " << mode << ", row " << r;
    }
    file.close();
    std::filesystem::remove(path);
  }
}

TEST(Hdf5ResultWriter, DecimationWritesRowsZeroNTwoN) {
  const std::string path = temporaryName("locosim_writer_decimation");
  const int every = 7, fed = 30;  // rows 0, 7, 14, 21, 28; blocks of 2 rows: several hand-offs
  {
    Hdf5ResultWriter writer(path, 2);
    OutputSettings settings;
    settings.sample_every_steps = every;
    writer.setOutputSettings(settings);
    writer.begin(richLayout());
    for (int r = 0; r < fed; ++r) writer.appendRow(richRow(r).data());
    writer.commit();
  }
  H5::H5File file(path, H5F_ACC_RDONLY);
  const std::vector<int> kept = {0, 7, 14, 21, 28};
  const std::vector<double> time = readDoubles(file.openDataSet("/time"));
  const std::vector<double> speed = readDoubles(file.openDataSet("/vehicle/speed"));
  const std::vector<double> load = readDoubles(file.openDataSet("/wheels/normal_load"));
  const std::vector<double> axle_time = readDoubles(file.openDataSet("/axles/time"));
  ASSERT_EQ(time.size(), kept.size());
  ASSERT_EQ(speed.size(), kept.size());
  ASSERT_EQ(load.size(), 4 * kept.size());
  for (std::size_t i = 0; i < kept.size(); ++i) {
    const std::vector<double> row = richRow(kept[i]);
    EXPECT_DOUBLE_EQ(time[i], row[0]);
    EXPECT_DOUBLE_EQ(axle_time[i], row[0]);
    EXPECT_DOUBLE_EQ(speed[i], row[1]);
    for (int k = 0; k < 4; ++k) EXPECT_DOUBLE_EQ(load[4 * i + k], row[4 + k]);
  }
  file.close();
  std::filesystem::remove(path);
}

TEST(Hdf5ResultWriter, GroupsHaveTimeAndCoordinatesAsAttachedDimensionScales) {
  const std::string path = temporaryName("locosim_writer_scales");
  {
    Hdf5ResultWriter writer(path, 4);
    writer.begin(richLayout());
    for (int r = 0; r < 9; ++r) writer.appendRow(richRow(r).data());
    writer.commit();
  }
  H5::H5File file(path, H5F_ACC_RDONLY);
  const H5::DataSet root_time = file.openDataSet("/time");
  EXPECT_GT(H5DSis_scale(root_time.getId()), 0);
  EXPECT_EQ(readStringAttribute(root_time, "axis"), "T");
  EXPECT_EQ(readStringAttribute(root_time, "standard_name"), "time");
  for (const std::string group : {"/vehicle", "/axles", "/wheels", "/friction", "/bodies/carbody"}) {
    const H5::DataSet time = file.openDataSet(group + "/time");
    EXPECT_GT(H5DSis_scale(time.getId()), 0) << group;
    EXPECT_EQ(scaleName(time), "time") << group;
    EXPECT_EQ(readStringAttribute(time, "units"), "s") << group;
    EXPECT_EQ(readDoubles(time), readDoubles(root_time)) << group;
  }
  EXPECT_FALSE(file.nameExists("/bodies/time"));  // a group without datasets of its own
  const H5::DataSet creep = file.openDataSet("/axles/creep");
  const H5::DataSet axle = file.openDataSet("/axles/axle");
  EXPECT_GT(H5DSis_scale(axle.getId()), 0);
  EXPECT_EQ(scaleName(axle), "axle");
  EXPECT_TRUE(attached(creep, file.openDataSet("/axles/time"), 0));
  EXPECT_TRUE(attached(creep, axle, 1));
  EXPECT_FALSE(attached(creep, root_time, 0));
  std::vector<int> axles(2);
  axle.read(axles.data(), H5::PredType::NATIVE_INT);
  EXPECT_EQ(axles, (std::vector<int>{1, 2}));
  EXPECT_EQ(readStringAttribute(axle, "units"), "1");
  const H5::DataSet wheel = file.openDataSet("/wheels/wheel");
  EXPECT_TRUE(attached(file.openDataSet("/wheels/normal_load"), wheel, 1));
  std::vector<char*> labels(4);
  H5::StrType label_type(H5::PredType::C_S1, H5T_VARIABLE);
  label_type.setCset(H5T_CSET_UTF8);
  wheel.read(labels.data(), label_type);
  EXPECT_EQ(std::string(labels[0]), "1L");
  EXPECT_EQ(std::string(labels[3]), "2R");
  H5Dvlen_reclaim(label_type.getId(), wheel.getSpace().getId(), H5P_DEFAULT, labels.data());
  EXPECT_FALSE(file.nameExists("/axles/wheel"));  // only the dimensions a group uses
  EXPECT_TRUE(attached(file.openDataSet("/bodies/carbody/x"), file.openDataSet("/bodies/carbody/time"), 0));

  // Text attributes are fixed-length strings (netCDF text attributes), long_name = description.
  H5::Attribute units = creep.openAttribute("units");
  EXPECT_FALSE(units.getStrType().isVariableStr());
  EXPECT_EQ(readStringAttribute(creep, "long_name"), "creep");
  EXPECT_EQ(readStringAttribute(creep, "description"), "creep");

  // Flags: flag_values in the data's type, flag_meanings one CF word per value.
  const H5::DataSet condition = file.openDataSet("/friction/condition");
  H5::Attribute flag_values = condition.openAttribute("flag_values");
  EXPECT_EQ(flag_values.getDataType(), H5::DataType(H5::PredType::NATIVE_INT32));
  std::vector<int> values(2);
  flag_values.read(H5::PredType::NATIVE_INT, values.data());
  EXPECT_EQ(values, (std::vector<int>{0, 1}));
  EXPECT_EQ(readStringAttribute(condition, "flag_meanings"), "dry wet_leaves");
  file.close();
  std::filesystem::remove(path);
}

TEST(Hdf5ResultWriter, WritesOnlyTheChosenGroupsAndRefusesUnknownOnes) {
  const std::string path = temporaryName("locosim_writer_groups");
  {
    Hdf5ResultWriter writer(path, 4);
    OutputSettings settings;
    settings.groups = {"axles"};
    settings.precision = OutputPrecision::Float32;
    settings.compression = false;
    writer.setOutputSettings(settings);
    writer.begin(richLayout());
    for (int r = 0; r < 5; ++r) writer.appendRow(richRow(r).data());
    writer.commit();
  }
  {
    H5::H5File file(path, H5F_ACC_RDONLY);
    EXPECT_TRUE(file.nameExists("/time"));
    EXPECT_TRUE(file.nameExists("/axles"));
    EXPECT_FALSE(file.nameExists("/vehicle"));
    EXPECT_FALSE(file.nameExists("/wheels"));
    const H5::DataSet creep = file.openDataSet("/axles/creep");
    EXPECT_EQ(creep.getDataType().getSize(), 4u);                  // float32
    EXPECT_EQ(file.openDataSet("/time").getDataType().getSize(), 8u);  // time stays float64
    EXPECT_EQ(file.openDataSet("/axles/time").getDataType().getSize(), 8u);
    EXPECT_FLOAT_EQ(static_cast<float>(readDoubles(creep)[9]), 0.02f * 4);
    file.close();
  }
  std::filesystem::remove(path);

  Hdf5ResultWriter writer(path, 4);
  OutputSettings settings;
  settings.groups = {"axles", "wagons"};
  settings.groups_origin = "study.yaml:40:11";
  writer.setOutputSettings(settings);
  try {
    writer.begin(richLayout());
    FAIL() << "an unknown group was accepted";
  } catch (const ConfigError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("study.yaml:40:11: output.groups"), std::string::npos) << message;
    EXPECT_NE(message.find("'wagons'"), std::string::npos) << message;
    EXPECT_NE(message.find("vehicle, axles, wheels, friction, bodies"), std::string::npos) << message;
  }
}

TEST(Hdf5ResultWriter, SizeLimitCountsSampledRowsAndStoredBytes) {
  // 1001 rows sampled every 10th: 101 rows; float32: time 8 + speed 4 + creep 2×4 + load 4×4 +
  // condition 4 + x 4 = 44 bytes, plus 5 group time copies × 8 = 84 bytes per row → 8484 bytes.
  const std::string path = temporaryName("locosim_writer_limit");
  OutputSettings settings;
  settings.sample_every_steps = 10;
  settings.precision = OutputPrecision::Float32;
  {
    Hdf5ResultWriter writer(path, 4);
    writer.setOutputSettings(settings);
    writer.limitSize(1001, 8484.0, "--max");
    EXPECT_NO_THROW(writer.begin(richLayout()));
  }
  Hdf5ResultWriter writer(path, 4);
  writer.setOutputSettings(settings);
  writer.limitSize(1001, 8483.0, "--max");
  try {
    writer.begin(richLayout());
    FAIL() << "8484 bytes were accepted below a limit of 8483";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("(101 rows x 84 bytes"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace locosim
