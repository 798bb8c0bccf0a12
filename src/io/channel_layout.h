// locosim — the signals a run records.
// Owns: the list of output channels (HDF5 dataset path, columns, unit, description) and
// their offsets in one flat row of doubles. A model declares its channels once, then fills
// one row per recorded step; a ResultSink stores the rows. Column order of a per-axle
// channel is axle 1 … n (axle 1 leading).
#pragma once

#include <string>
#include <vector>

namespace locosim {

enum class ChannelType { Float64, UInt8, Int32 };

struct ChannelSpec {
  std::string path;         ///< HDF5 dataset path, e.g. "/axles/creep"
  int columns = 1;          ///< 1 = a series; n = (n_steps × n) dataset
  std::string unit;         ///< stored as the "units" attribute, e.g. "m/s", "1" for dimensionless
  std::string description;  ///< stored as the "description" attribute
  ChannelType type = ChannelType::Float64;
};

class ChannelLayout {
 public:
  /// Adds a channel; returns the offset of its first column in the row.
  int add(ChannelSpec spec) {
    const int offset = row_size_;
    row_size_ += spec.columns;
    offsets_.push_back(offset);
    channels_.push_back(std::move(spec));
    return offset;
  }

  const std::vector<ChannelSpec>& channels() const { return channels_; }
  int offset(std::size_t channel) const { return offsets_[channel]; }
  int rowSize() const { return row_size_; }
  /// Index of the channel at `path`, or -1.
  int find(const std::string& path) const {
    for (std::size_t i = 0; i < channels_.size(); ++i)
      if (channels_[i].path == path) return static_cast<int>(i);
    return -1;
  }

 private:
  std::vector<ChannelSpec> channels_;
  std::vector<int> offsets_;
  int row_size_ = 0;
};

}  // namespace locosim
