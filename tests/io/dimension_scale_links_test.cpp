// Tests of the dataset-to-scale links: HDF5's own dimension scale library (H5DSis_attached,
// H5DSget_num_scales, H5DSiterate_scales) reads them as attachments, and the attributes have
// the types, shapes and entries H5DSattach_scale gives the same attachments in another file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <hdf5.h>
#include <H5DSpublic.h>  // after hdf5.h, which it needs

#include <filesystem>
#include <string>
#include <vector>

#include "io/dimension_scale_links.h"

namespace locosim {
namespace {

std::string temporaryName(const std::string& stem) {
  return (std::filesystem::temp_directory_path() / (stem + "_" + std::to_string(::getpid()) + ".h5")).string();
}

/// A file with scales `time` (3) and `axle` (2) and datasets `a` (3), `b` (3 × 2), `c` (3 × 2),
/// attached as a: time; b: time, axle; c: time, axle — by `linked` (DimensionScaleLinks) or by
/// H5DSattach_scale.
struct SmallFile {
  hid_t file = -1, time = -1, axle = -1, a = -1, b = -1, c = -1;

  SmallFile(const std::string& path, bool linked) {
    file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    const hsize_t three = 3, table[2] = {3, 2}, two = 2;
    const hid_t series = H5Screate_simple(1, &three, nullptr), tables = H5Screate_simple(2, table, nullptr),
                axles = H5Screate_simple(1, &two, nullptr);
    auto make = [&](const char* name, hid_t space) {
      return H5Dcreate2(file, name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    };
    time = make("time", series);
    axle = make("axle", axles);
    a = make("a", series);
    b = make("b", tables);
    c = make("c", tables);
    H5DSset_scale(time, "time");
    H5DSset_scale(axle, "axle");
    if (linked) {
      DimensionScaleLinks links;
      links.attach(a, 1, 0, time);
      links.attach(b, 2, 0, time);
      links.attach(b, 2, 1, axle);
      links.attach(c, 2, 0, time);
      links.attach(c, 2, 1, axle);
      links.write();
    } else {
      H5DSattach_scale(a, time, 0);
      H5DSattach_scale(b, time, 0);
      H5DSattach_scale(b, axle, 1);
      H5DSattach_scale(c, time, 0);
      H5DSattach_scale(c, axle, 1);
    }
    H5Sclose(series);
    H5Sclose(tables);
    H5Sclose(axles);
  }
  ~SmallFile() {
    for (hid_t d : {time, axle, a, b, c}) H5Dclose(d);
    H5Fclose(file);
  }
};

/// The names of the datasets in `scale`'s REFERENCE_LIST, with their dimensions, in order.
std::vector<std::string> referenceList(hid_t scale) {
  const hid_t attribute = H5Aopen(scale, "REFERENCE_LIST", H5P_DEFAULT);
  const hid_t space = H5Aget_space(attribute);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  struct Entry {
    hobj_ref_t dataset;
    int dimension;
  };
  const hid_t type = H5Tcreate(H5T_COMPOUND, sizeof(Entry));
  H5Tinsert(type, "dataset", HOFFSET(Entry, dataset), H5T_STD_REF_OBJ);
  H5Tinsert(type, "dimension", HOFFSET(Entry, dimension), H5T_NATIVE_INT);
  std::vector<Entry> entries(static_cast<std::size_t>(n));
  H5Aread(attribute, type, entries.data());
  std::vector<std::string> names;
  for (Entry& e : entries) {
    const hid_t object = H5Rdereference2(scale, H5P_DEFAULT, H5R_OBJECT, &e.dataset);
    char name[32] = {0};
    H5Iget_name(object, name, sizeof name);
    names.push_back(std::string(name) + ":" + std::to_string(e.dimension));
    H5Dclose(object);
  }
  H5Tclose(type);
  H5Sclose(space);
  H5Aclose(attribute);
  return names;
}

/// True when the attribute `name` of `x` and of `y` have equal stored types and shapes.
bool sameTypeAndShape(hid_t x, hid_t y, const char* name) {
  const hid_t ax = H5Aopen(x, name, H5P_DEFAULT), ay = H5Aopen(y, name, H5P_DEFAULT);
  const hid_t tx = H5Aget_type(ax), ty = H5Aget_type(ay), sx = H5Aget_space(ax), sy = H5Aget_space(ay);
  const bool same = H5Tequal(tx, ty) > 0 && H5Sextent_equal(sx, sy) > 0 && H5Tget_size(tx) == H5Tget_size(ty);
  for (hid_t t : {tx, ty}) H5Tclose(t);
  for (hid_t s : {sx, sy}) H5Sclose(s);
  for (hid_t a : {ax, ay}) H5Aclose(a);
  return same;
}

herr_t countScale(hid_t, unsigned, hid_t, void* count) {
  ++*static_cast<int*>(count);
  return 0;
}

TEST(DimensionScaleLinks, ReadAsAttachmentsByHdf5AndMatchH5dsAttachScale) {
  const std::string linked_path = temporaryName("dimension_links"), reference_path = temporaryName("dimension_h5ds");
  {
    SmallFile linked(linked_path, true), reference(reference_path, false);
    for (const SmallFile* f : {&linked, &reference}) {
      EXPECT_GT(H5DSis_attached(f->a, f->time, 0), 0);
      EXPECT_GT(H5DSis_attached(f->b, f->time, 0), 0);
      EXPECT_GT(H5DSis_attached(f->b, f->axle, 1), 0);
      EXPECT_GT(H5DSis_attached(f->c, f->axle, 1), 0);
      EXPECT_EQ(H5DSis_attached(f->b, f->axle, 0), 0);
      EXPECT_EQ(H5DSget_num_scales(f->b, 0), 1);
      EXPECT_EQ(H5DSget_num_scales(f->b, 1), 1);
      int count = 0;
      H5DSiterate_scales(f->c, 1, nullptr, countScale, &count);
      EXPECT_EQ(count, 1);
    }
    EXPECT_EQ(referenceList(linked.time), (std::vector<std::string>{"/a:0", "/b:0", "/c:0"}));
    EXPECT_EQ(referenceList(linked.axle), (std::vector<std::string>{"/b:1", "/c:1"}));
    EXPECT_EQ(referenceList(linked.time), referenceList(reference.time));
    EXPECT_EQ(referenceList(linked.axle), referenceList(reference.axle));
    EXPECT_TRUE(sameTypeAndShape(linked.time, reference.time, "REFERENCE_LIST"));
    EXPECT_TRUE(sameTypeAndShape(linked.axle, reference.axle, "REFERENCE_LIST"));
    EXPECT_TRUE(sameTypeAndShape(linked.a, reference.a, "DIMENSION_LIST"));
    EXPECT_TRUE(sameTypeAndShape(linked.b, reference.b, "DIMENSION_LIST"));
  }
  std::filesystem::remove(linked_path);
  std::filesystem::remove(reference_path);
}

}  // namespace
}  // namespace locosim
