// locosim — chunk encoder (see chunk_encoder.h).
#include "io/chunk_encoder.h"

#include <libdeflate.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <new>
#include <stdexcept>
#include <string>

namespace locosim {

void shuffleBytes(const unsigned char* data, std::size_t bytes, std::size_t element_size, unsigned char* out) {
  if (bytes == 0) return;  // an empty chunk: nothing to move (and memcpy may not see null pointers)
  if (element_size <= 1) {
    std::memcpy(out, data, bytes);
    return;
  }
  const std::size_t elements = bytes / element_size;
  if (element_size == 8) {  // the common case, unrolled by the compiler
    for (std::size_t e = 0; e < elements; ++e)
      for (std::size_t k = 0; k < 8; ++k) out[k * elements + e] = data[e * 8 + k];
  } else {
    for (std::size_t e = 0; e < elements; ++e)
      for (std::size_t k = 0; k < element_size; ++k) out[k * elements + e] = data[e * element_size + k];
  }
  const std::size_t whole = elements * element_size;
  std::memcpy(out + whole, data + whole, bytes - whole);
}

ChunkEncoder::ChunkEncoder(int deflate_level) : compressor_(libdeflate_alloc_compressor(deflate_level)) {
  if (!compressor_) throw std::runtime_error("cannot create a deflate compressor at level " + std::to_string(deflate_level));
}

ChunkEncoder::~ChunkEncoder() { libdeflate_free_compressor(compressor_); }

void ChunkEncoder::encode(const unsigned char* data, std::size_t bytes, std::size_t element_size,
                          std::vector<unsigned char>& out) {
  shuffled_.resize(bytes);
  shuffleBytes(data, bytes, element_size, shuffled_.data());
  out.resize(libdeflate_zlib_compress_bound(compressor_, bytes));
  const std::size_t size = libdeflate_zlib_compress(compressor_, shuffled_.data(), bytes, out.data(), out.size());
  if (size == 0) throw std::runtime_error("deflate failed on a chunk of " + std::to_string(bytes) + " bytes");
  out.resize(size);
}

}  // namespace locosim
