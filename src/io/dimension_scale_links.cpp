// locosim — dataset-to-scale links (see dimension_scale_links.h).
#include "io/dimension_scale_links.h"

#include <H5Cpp.h>

#include <string>

namespace locosim {
namespace {

/// An HDF5 identifier closed when the scope ends.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t), const char* what) : id_(id), close_(close) {
    if (id_ < 0) throw H5::Exception(what, "cannot write the dimension scale links");
  }
  ~Handle() { close_(id_); }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  operator hid_t() const { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

void check(herr_t status, const char* what) {
  if (status < 0) throw H5::Exception(what, "cannot write the dimension scale links");
}

hobj_ref_t referenceTo(hid_t object) {
  hobj_ref_t reference{};
  check(H5Rcreate(&reference, object, ".", H5R_OBJECT, -1), "H5Rcreate");
  return reference;
}

}  // namespace

void DimensionScaleLinks::attach(hid_t dataset, int rank, unsigned dimension, hid_t scale) {
  Dataset* linked = nullptr;
  for (Dataset& d : datasets_)
    if (d.id == dataset) linked = &d;
  if (!linked) {
    datasets_.push_back({dataset, std::vector<std::vector<hobj_ref_t>>(static_cast<std::size_t>(rank))});
    linked = &datasets_.back();
  }
  Scale* found = nullptr;
  for (Scale& s : scales_)
    if (s.id == scale) found = &s;
  if (!found) {
    scales_.push_back({scale, referenceTo(scale), {}});
    found = &scales_.back();
  }
  linked->scales.at(dimension).push_back(found->self);
  found->references.push_back({referenceTo(dataset), dimension});
}

void DimensionScaleLinks::write() {
  {
    Handle list_type(H5Tvlen_create(H5T_STD_REF_OBJ), H5Tclose, "H5Tvlen_create");
    for (Dataset& d : datasets_) {
      const hsize_t rank = d.scales.size();
      Handle space(H5Screate_simple(1, &rank, nullptr), H5Sclose, "H5Screate_simple");
      std::vector<hvl_t> lists(d.scales.size());
      for (std::size_t k = 0; k < lists.size(); ++k) lists[k] = {d.scales[k].size(), d.scales[k].empty() ? nullptr : d.scales[k].data()};
      Handle attribute(H5Acreate2(d.id, "DIMENSION_LIST", list_type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                       "H5Acreate2 DIMENSION_LIST");
      check(H5Awrite(attribute, list_type, lists.data()), "H5Awrite DIMENSION_LIST");
    }
  }
  Handle reference_type(H5Tcreate(H5T_COMPOUND, sizeof(Reference)), H5Tclose, "H5Tcreate");
  check(H5Tinsert(reference_type, "dataset", HOFFSET(Reference, dataset), H5T_STD_REF_OBJ), "H5Tinsert");
  check(H5Tinsert(reference_type, "dimension", HOFFSET(Reference, dimension), H5T_NATIVE_INT), "H5Tinsert");
  for (Scale& s : scales_) {
    const hsize_t count = s.references.size();
    Handle space(H5Screate_simple(1, &count, nullptr), H5Sclose, "H5Screate_simple");
    Handle attribute(H5Acreate2(s.id, "REFERENCE_LIST", reference_type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                     "H5Acreate2 REFERENCE_LIST");
    check(H5Awrite(attribute, reference_type, s.references.data()), "H5Awrite REFERENCE_LIST");
  }
}

}  // namespace locosim
