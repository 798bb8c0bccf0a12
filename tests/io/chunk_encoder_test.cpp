// locosim — tests of the chunk encoder: HDF5's shuffle byte order (from its definition) and
// zlib streams that zlib's own inflate (an independent decoder) turns back into the chunk.
#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "io/chunk_encoder.h"

namespace locosim {
namespace {

/// The inverse of HDF5's shuffle, written from its definition: byte k of element e is at k·n + e.
std::vector<unsigned char> unshuffled(const std::vector<unsigned char>& shuffled, std::size_t element_size) {
  const std::size_t n = shuffled.size() / element_size;
  std::vector<unsigned char> out(shuffled.size());
  for (std::size_t e = 0; e < n; ++e)
    for (std::size_t k = 0; k < element_size; ++k) out[e * element_size + k] = shuffled[k * n + e];
  std::copy(shuffled.begin() + static_cast<std::ptrdiff_t>(n * element_size), shuffled.end(),
            out.begin() + static_cast<std::ptrdiff_t>(n * element_size));
  return out;
}

std::vector<unsigned char> inflated(const std::vector<unsigned char>& stream, std::size_t size) {
  std::vector<unsigned char> out(size + 16);
  uLongf length = out.size();
  EXPECT_EQ(uncompress(out.data(), &length, stream.data(), stream.size()), Z_OK);
  out.resize(length);
  return out;
}

template <typename T>
std::vector<unsigned char> bytesOf(const std::vector<T>& values) {
  std::vector<unsigned char> bytes(values.size() * sizeof(T));
  std::memcpy(bytes.data(), values.data(), bytes.size());
  return bytes;
}

/// Encodes, inflates with zlib, unshuffles: the original bytes again.
void expectRoundTrip(const std::vector<unsigned char>& data, std::size_t element_size, int level) {
  ChunkEncoder encoder(level);
  std::vector<unsigned char> stream;
  encoder.encode(data.data(), data.size(), element_size, stream);
  EXPECT_EQ(unshuffled(inflated(stream, data.size()), element_size), data);
}

TEST(ChunkEncoder, ShufflePutsEachByteOfTheElementsTogether) {
  const unsigned char elements[] = {0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07};  // two 3-byte elements, one byte left
  unsigned char out[7];
  shuffleBytes(elements, 7, 3, out);
  const unsigned char expected[] = {0x01, 0x04, 0x02, 0x05, 0x03, 0x06, 0x07};
  EXPECT_EQ(0, std::memcmp(out, expected, 7));
}

TEST(ChunkEncoder, VaryingValuesInflateBackToTheChunk) {
  std::mt19937 random(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> signal(4096);
  for (std::size_t i = 0; i < signal.size(); ++i) signal[i] = 1e5 * std::sin(1e-3 * i) + noise(random);
  for (int level : {1, 4, 9}) expectRoundTrip(bytesOf(signal), 8, level);
  std::vector<float> single(signal.begin(), signal.end());
  expectRoundTrip(bytesOf(single), 4, 4);
}

TEST(ChunkEncoder, ConstantAndHeldValuesInflateBackToTheChunkAndCompressToAFewBytes) {
  const std::vector<double> constant(3334, 657270.0);
  ChunkEncoder encoder(4);
  std::vector<unsigned char> stream;
  encoder.encode(bytesOf(constant).data(), constant.size() * 8, 8, stream);
  EXPECT_LT(stream.size(), 400u);  // 26.7 kB of one value
  expectRoundTrip(bytesOf(constant), 8, 4);

  std::vector<double> held(4001, 0.0);  // a notch-like schedule with the padding zeros after it
  for (std::size_t i = 0; i < 3000; ++i) held[i] = i < 2000 ? 8.0 * i / 2000.0 : 8.0;
  expectRoundTrip(bytesOf(held), 8, 4);
  std::vector<double> steps(4096);
  for (std::size_t i = 0; i < steps.size(); ++i) steps[i] = static_cast<double>(i / 700);
  expectRoundTrip(bytesOf(steps), 8, 1);
  // Runs of every length from 1 to 600, and flags of one byte.
  std::vector<unsigned char> runs;
  for (int length = 1; runs.size() < 200000 && length <= 600; ++length) runs.insert(runs.end(), length, static_cast<unsigned char>(length));
  expectRoundTrip(runs, 1, 4);
  expectRoundTrip(std::vector<unsigned char>(4096, 1), 1, 4);
  expectRoundTrip(std::vector<unsigned char>(), 8, 4);
}

}  // namespace
}  // namespace locosim
