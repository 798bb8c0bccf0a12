// locosim — one chunk of a dataset encoded as HDF5's shuffle and deflate filters store it.
// Owns: the byte shuffle of HDF5's shuffle filter (byte k of every element, then byte k + 1, …)
// followed by a zlib stream (deflate, as HDF5's deflate filter writes with zlib), so that a chunk
// can be encoded outside the HDF5 library, on any thread, and handed to H5Dwrite_chunk; every
// HDF5, netCDF-4, h5py or xarray reader decodes it with the dataset's declared filters.
// The compressor is libdeflate (its levels 1…12; the writer passes output.deflate_level 1…9).
// Not thread-safe: one encoder per thread.
#pragma once

#include <cstddef>
#include <vector>

struct libdeflate_compressor;

namespace locosim {

class ChunkEncoder {
 public:
  /// `deflate_level` 1…12 (libdeflate's scale, 1 fastest).
  explicit ChunkEncoder(int deflate_level);
  ~ChunkEncoder();
  ChunkEncoder(const ChunkEncoder&) = delete;
  ChunkEncoder& operator=(const ChunkEncoder&) = delete;

  /// Shuffles `bytes` bytes of elements of `element_size` bytes (HDF5's H5Z shuffle: a
  /// trailing remainder that is not a whole element is copied as it is) and deflates them
  /// into `out` (replaced). Throws std::runtime_error if the compressor fails.
  void encode(const unsigned char* data, std::size_t bytes, std::size_t element_size, std::vector<unsigned char>& out);

 private:
  libdeflate_compressor* compressor_ = nullptr;
  std::vector<unsigned char> shuffled_;
};

/// HDF5's shuffle filter on `bytes` bytes of `element_size`-byte elements, into `out` (same size).
void shuffleBytes(const unsigned char* data, std::size_t bytes, std::size_t element_size, unsigned char* out);

}  // namespace locosim
