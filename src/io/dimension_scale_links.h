// locosim — the links between datasets and their dimension scales, written once per object.
// Owns: the DIMENSION_LIST attribute of every dataset (per dimension, a variable-length list of
// object references to its scales) and the REFERENCE_LIST attribute of every scale (the
// datasets and dimensions it is attached to, in the order attached), exactly as HDF5's
// high-level H5DSattach_scale stores them (HDF5 Dimension Scale Specification 1.0; the types of
// the HDF5 1.10 library: a vlen of H5T_STD_REF_OBJ, and a compound {"dataset":
// H5T_STD_REF_OBJ, "dimension": int} of the C struct's size), so netCDF-4, h5py and xarray
// readers see the same scales. H5DSattach_scale rereads, deletes and recreates both attributes
// on every call, a cost growing with the datasets already attached; here each is written once,
// by write(), after every attach() is known. The scales themselves are made by H5DSset_scale
// (CLASS, NAME). Object references name objects, not frames or units.
#pragma once

#include <hdf5.h>

#include <vector>

namespace locosim {

class DimensionScaleLinks {
 public:
  /// Records that dimension `dimension` of `dataset` (of rank `rank`) has the scale `scale`.
  /// Both are open datasets of one file and stay open until write(). Throws H5::Exception.
  void attach(hid_t dataset, int rank, unsigned dimension, hid_t scale);
  /// Writes every DIMENSION_LIST and REFERENCE_LIST attribute. Throws H5::Exception.
  void write();

 private:
  struct Reference {  // one REFERENCE_LIST element, laid out as HDF5's H5DS writes it
    hobj_ref_t dataset;
    unsigned int dimension;
  };
  struct Dataset {
    hid_t id;
    std::vector<std::vector<hobj_ref_t>> scales;  // per dimension
  };
  struct Scale {
    hid_t id;
    hobj_ref_t self;
    std::vector<Reference> references;
  };
  std::vector<Dataset> datasets_;
  std::vector<Scale> scales_;
};

}  // namespace locosim
