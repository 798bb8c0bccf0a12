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
namespace {

/// Runs of equal bytes at least this long on average make a chunk a run-length chunk.
constexpr std::size_t kRunChunkMeanRun = 128;

std::size_t countRuns(const unsigned char* data, std::size_t bytes) {
  std::size_t runs = bytes > 0 ? 1 : 0;
  for (std::size_t i = 1; i < bytes; ++i) runs += data[i] != data[i - 1];
  return runs;
}

/// Deflate's bit stream: least significant bit first; Huffman codes most significant bit first.
class BitWriter {
 public:
  explicit BitWriter(std::vector<unsigned char>& out) : out_(out) {}
  void bits(unsigned value, int count) {
    buffer_ |= static_cast<unsigned long long>(value) << filled_;
    filled_ += count;
    while (filled_ >= 8) {
      out_.push_back(static_cast<unsigned char>(buffer_));
      buffer_ >>= 8;
      filled_ -= 8;
    }
  }
  void code(unsigned code, int length) {  // a Huffman code, reversed into stream order
    unsigned reversed = 0;
    for (int i = 0; i < length; ++i) reversed |= ((code >> i) & 1u) << (length - 1 - i);
    bits(reversed, length);
  }
  void flush() {
    if (filled_ > 0) bits(0, 8 - filled_);
  }

 private:
  std::vector<unsigned char>& out_;
  unsigned long long buffer_ = 0;
  int filled_ = 0;
};

/// Literal/length symbol of deflate's fixed Huffman code (RFC 1951, 3.2.6).
void fixedSymbol(BitWriter& w, unsigned symbol) {
  if (symbol < 144) w.code(0x30 + symbol, 8);
  else if (symbol < 256) w.code(0x190 + (symbol - 144), 9);
  else if (symbol < 280) w.code(symbol - 256, 7);
  else w.code(0xC0 + (symbol - 280), 8);
}

/// A match of `length` (3…258) bytes at distance 1: the previous byte repeated.
void repeatPrevious(BitWriter& w, unsigned length) {
  static const unsigned base[] = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                                  31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
  static const int extra[] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
  unsigned s = 28;
  while (base[s] > length) --s;
  fixedSymbol(w, 257 + s);
  if (extra[s] > 0) w.bits(length - base[s], extra[s]);
  w.code(0, 5);  // distance code 0: distance 1
}

/// A zlib stream of `data` as one fixed-Huffman deflate block of literals and distance-1
/// matches: for data made of long runs (a constant channel, a held value, the padding).
void encodeRuns(const unsigned char* data, std::size_t bytes, std::vector<unsigned char>& out) {
  out.clear();
  out.push_back(0x78);  // zlib header: deflate, 32 kB window; (0x789C % 31 == 0)
  out.push_back(0x9C);
  BitWriter w(out);
  w.bits(1, 1);  // BFINAL
  w.bits(1, 2);  // BTYPE 01: fixed Huffman codes
  for (std::size_t i = 0; i < bytes;) {
    std::size_t end = i + 1;
    while (end < bytes && data[end] == data[i]) ++end;
    fixedSymbol(w, data[i]);
    std::size_t left = end - i - 1;
    while (left >= 3) {
      const std::size_t length = left >= 258 + 3 || left <= 258 ? std::min<std::size_t>(left, 258) : left - 3;
      repeatPrevious(w, static_cast<unsigned>(length));
      left -= length;
    }
    for (; left > 0; --left) fixedSymbol(w, data[i]);
    i = end;
  }
  fixedSymbol(w, 256);  // end of block
  w.flush();
  const std::uint32_t adler = libdeflate_adler32(1, data, bytes);
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<unsigned char>(adler >> shift));
}

}  // namespace

void shuffleBytes(const unsigned char* data, std::size_t bytes, std::size_t element_size, unsigned char* out) {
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
  // Long runs (constant or held channels) go as runs: libdeflate's match finder visits every
  // byte of a run, which made such chunks as slow as any other.
  if (countRuns(shuffled_.data(), bytes) * kRunChunkMeanRun <= bytes) {
    encodeRuns(shuffled_.data(), bytes, out);
    return;
  }
  out.resize(libdeflate_zlib_compress_bound(compressor_, bytes));
  const std::size_t size = libdeflate_zlib_compress(compressor_, shuffled_.data(), bytes, out.data(), out.size());
  if (size == 0) throw std::runtime_error("deflate failed on a chunk of " + std::to_string(bytes) + " bytes");
  out.resize(size);
}

}  // namespace locosim
