// locosim — HDF5 result writer (see hdf5_result_writer.h).
// Rows are gathered column-major in a block; a full block joins a queue. Encoding a block's
// chunks (conversion to the stored type, shuffle, deflate) needs no HDF5 call and runs without
// the HDF5 lock, one dataset's chunk at a time, on the background thread and, when the queue
// grows long or at commit, on the run's thread too; the datasets holding the same values (the
// groups' copies of /time) share one encoded chunk. The encoded blocks go to the file in order,
// each chunk whole (H5Dwrite_chunk) under the process-wide HDF5 lock, so several writers
// (`locosim compare`) compress in parallel. Dimension scales are made by HDF5's high-level
// library (H5DSset_scale) and linked to the datasets by io/dimension_scale_links.h.
#include "io/hdf5_result_writer.h"

#include <H5Cpp.h>
#include <H5DSpublic.h>
#include <fcntl.h>
#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <atomic>
#include <condition_variable>
#include <cstring>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <exception>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/errors.h"
#include "io/chunk_encoder.h"
#include "io/dimension_scale_links.h"

namespace locosim {

namespace {

/// Debian's HDF5 C library carries its own thread-safety lock, but HDF5 does not support its
/// C++ API from several threads (the wrapper objects and error handling are not covered):
/// every call into the library, from any writer of this process (runs in parallel by
/// `locosim compare`), holds this lock.
std::mutex& hdf5Library() {
  static std::mutex lock;
  return lock;
}

/// A text attribute as a fixed-length UTF-8 string (netCDF reads it as a text attribute,
/// NC_CHAR; a variable-length one would be a string array). An empty text is one NUL byte.
/// (HDF5's C API: the same type and attribute as the C++ wrappers make, at a third of the calls.)
void writeStringAttribute(H5::H5Object& object, const std::string& name, const std::string& value) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  const hid_t space = H5Screate(H5S_SCALAR);
  const std::string stored = value.empty() ? std::string(1, '\0') : value;
  hid_t attribute = -1;
  const bool written = type >= 0 && space >= 0 && H5Tset_size(type, stored.size()) >= 0 &&
                       H5Tset_cset(type, H5T_CSET_UTF8) >= 0 && H5Tset_strpad(type, H5T_STR_NULLTERM) >= 0 &&
                       (attribute = H5Acreate2(object.getId(), name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT)) >= 0 &&
                       H5Awrite(attribute, type, stored.data()) >= 0;
  if (attribute >= 0) H5Aclose(attribute);
  if (space >= 0) H5Sclose(space);
  if (type >= 0) H5Tclose(type);
  if (!written) throw H5::Exception("writeStringAttribute", "cannot write the attribute " + name);
}

/// How a channel's values are stored.
enum class Storage { Float64, Float32, UInt8, Int32 };

Storage storageOf(ChannelType type, OutputPrecision precision) {
  switch (type) {
    case ChannelType::UInt8: return Storage::UInt8;
    case ChannelType::Int32: return Storage::Int32;
    case ChannelType::Float64: break;
  }
  return precision == OutputPrecision::Float32 ? Storage::Float32 : Storage::Float64;
}

const H5::PredType& nativeType(Storage storage) {
  switch (storage) {
    case Storage::Float32: return H5::PredType::NATIVE_FLOAT;
    case Storage::UInt8: return H5::PredType::NATIVE_UINT8;
    case Storage::Int32: return H5::PredType::NATIVE_INT32;
    case Storage::Float64: break;
  }
  return H5::PredType::NATIVE_DOUBLE;
}

int bytesOf(Storage storage) {
  switch (storage) {
    case Storage::Float32: return 4;
    case Storage::UInt8: return 1;
    case Storage::Int32: return 4;
    case Storage::Float64: break;
  }
  return 8;
}

/// The top-level group of a dataset path ("/axles/creep" → "axles"; "/time" → "").
std::string topGroupOf(const std::string& path) {
  const std::size_t end = path.find('/', 1);
  return end == std::string::npos ? std::string() : path.substr(1, end - 1);
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& n : names) text += (text.empty() ? "" : ", ") + n;
  return text;
}

/// HDF5's shuffle and deflate filters allocate and free a chunk buffer and zlib's state (about
/// 256 kB) for every chunk they write, in the writer thread's malloc arena. With glibc's
/// default thresholds each free hands the pages back to the kernel (madvise) and the next
/// chunk faults them in again: that tripled the wall time of a compressed single-wheelset run
/// (case2_acceleration: 0.9 s instead of 0.4 s). Raising the trim and mmap thresholds once
/// lets the process reuse that memory (a few MB stay allocated).
void keepFilterMemory() {
  static std::once_flag once;
  std::call_once(once, [] {
    mallopt(M_MMAP_THRESHOLD, 16 * 1024 * 1024);
    mallopt(M_TRIM_THRESHOLD, 64 * 1024 * 1024);
  });
}

/// A file was left open by abandon(): the process must not run HDF5's exit-time cleanup.
std::atomic<bool> g_abandoned{false};

/// Turns HDF5 error printing off for the calling thread (the error stack is per thread).
void silenceHdf5() {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  H5::Exception::dontPrint();
}

/// The cause of a failed HDF5 call: the system's error (errno of the failed write, e.g.
/// "No space left on device"), else HDF5's own message.
std::string causeOf(const H5::Exception& e, int saved_errno) {
  if (saved_errno != 0) return std::strerror(saved_errno);
  const std::string detail = e.getDetailMsg();
  return detail.empty() ? std::string("HDF5 error") : detail;
}

/// Runs `body` (HDF5 calls); an HDF5 failure becomes OutputError(file, cause).
/// `failed` is set when it does.
template <typename Body>
void guarded(const std::string& file, std::atomic<bool>& failed, Body&& body) {
  errno = 0;
  try {
    body();
  } catch (const H5::Exception& e) {
    const int saved = errno;
    failed = true;
    throw OutputError(file, causeOf(e, saved));
  }
}

std::string parentOf(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  return slash == 0 || slash == std::string::npos ? "/" : path.substr(0, slash);
}

}  // namespace

struct Hdf5ResultWriter::File {
  // A pointer so that a file whose close failed (a full disk when flushing) is never closed a
  // second time by its destructor: HDF5 crashes on that; the object is then left unfreed.
  std::unique_ptr<H5::H5File> h5;
  ChannelLayout layout;
  std::vector<H5::DataSet> datasets;  // every dataset written per block, parallel to `outputs`
  /// One dataset filled from the rows: a channel, or a group's copy of /time.
  struct Output {
    int offset = 0;   // first column in the row
    int columns = 1;
    int rank = 1;
    Storage storage = Storage::Float64;
    int source = 0;   // index into `sources`: datasets with equal values share their chunks
  };
  std::vector<Output> outputs;
  /// Distinct chunk contents of a block: (offset, columns, storage). The copies of /time in the
  /// groups are one source, encoded once per block and written to every copy.
  struct Source {
    int offset = 0;
    int columns = 1;
    Storage storage = Storage::Float64;
  };
  std::vector<Source> sources;
  std::vector<H5::DataSet> scales;    // coordinate variables, kept open until the file closes
  std::set<std::string> groups{"/"};
  hsize_t block_rows = 0;           // R, rows per block (and chunk length)
  bool compress = true;
  int deflate_level = OutputSettings::kDefaultDeflateLevel;

  /// A block of rows, column-major (values[k·R + r]), and, once encoded, each source's chunk
  /// as stored in the file (shuffled and deflated, or raw without compression; always a whole
  /// chunk of R rows, the rows past the end of the run zero).
  struct Block {
    std::unique_ptr<double[]> values;
    hsize_t rows = 0;
    std::vector<std::vector<unsigned char>> chunks;  // per source
    std::size_t claimed = 0;  // sources handed to an encoding thread
    std::size_t encoded = 0;  // sources encoded
  };
  std::unique_ptr<Block> filling;                // the block the run fills
  std::deque<std::unique_ptr<Block>> queue;      // full blocks, oldest first, until written
  std::vector<std::unique_ptr<Block>> spare;     // written blocks, for reuse
  hsize_t rows_written = 0;
  bool writing_file = false;        // a thread is working on the file (metadata or the front blocks' chunks)
  /// The file's metadata work, in order: creating the datasets with their attributes and scales
  /// (queued by begin()), then the attributes the run sets. Done by the background thread while
  /// the run goes on (or by the run's thread at commit), before any chunk is written: the run
  /// does not wait for HDF5's metadata.
  std::deque<std::function<void()>> metadata;
  /// Queued blocks beyond this make the run encode too (bounds the memory when the run
  /// produces rows faster than one thread encodes them).
  std::size_t max_queued_blocks = 4;
  /// Null or true: the background thread encodes; false: the run's thread alone.
  const std::atomic<bool>* background_allowed = nullptr;
  bool backgroundAllowed() const {
    return background_allowed == nullptr || background_allowed->load(std::memory_order_relaxed);
  }

  /// Per encoding thread: its compressor and conversion buffers.
  struct Scratch {
    std::unique_ptr<ChunkEncoder> encoder;
    std::vector<unsigned char> raw;   // one chunk in its stored type, row-major
  };
  Scratch background_scratch, caller_scratch;

  /// Per source, the last chunk encoded: its stored bytes before encoding and its encoded
  /// bytes. A chunk equal to the last one (a signal held constant over whole blocks, e.g. the
  /// speed at the speed limit, a flag, a static load) is not encoded again: the encoding is
  /// deterministic, so the file holds the same bytes.
  struct LastChunk {
    std::vector<unsigned char> raw, encoded;
  };
  std::vector<LastChunk> last_chunks;  // per source
  std::mutex last_chunks_mutex;

  // Background encoder and writer.
  std::thread thread;
  std::mutex mutex;                 // guards queue, spare, the blocks' counters, writing_file, stop, error
  std::condition_variable changed;
  bool stop = false;
  std::exception_ptr error;

  H5::Group openGroup(const std::string& path) {
    if (path.empty() || path == "/") return h5->openGroup("/");
    std::size_t start = 1;
    while (start <= path.size()) {
      const std::size_t end = path.find('/', start);
      const std::string partial = path.substr(0, end == std::string::npos ? path.size() : end);
      if (!groups.count(partial)) {
        h5->createGroup(partial);
        groups.insert(partial);
      }
      if (end == std::string::npos) break;
      start = end + 1;
    }
    return h5->openGroup(path);
  }

  std::unique_ptr<Block> newBlock() {
    auto block = std::make_unique<Block>();
    block->values.reset(new double[block_rows * layout.rowSize()]);
    block->chunks.resize(sources.size());
    return block;
  }

  /// Encodes source `s` of `block` into block.chunks[s] (no HDF5 call, no lock held).
  void encodeSource(Block& block, std::size_t s, Scratch& scratch) {
    const Source& source = sources[s];
    const double* first = block.values.get() + static_cast<std::size_t>(source.offset) * block_rows;
    const std::size_t columns = static_cast<std::size_t>(source.columns);
    const std::size_t element = static_cast<std::size_t>(bytesOf(source.storage));
    const std::size_t rows = static_cast<std::size_t>(block.rows);
    const std::size_t bytes = static_cast<std::size_t>(block_rows) * columns * element;
    std::vector<unsigned char>& target = compress ? scratch.raw : block.chunks[s];
    target.resize(bytes);
    unsigned char* out = target.data();
    // The values in the stored type, row-major ((time × columns)), converted as C++ does.
    auto convert = [&](auto zero) {
      using T = decltype(zero);
      T* values = reinterpret_cast<T*>(out);
      for (std::size_t r = 0; r < rows; ++r)
        for (std::size_t k = 0; k < columns; ++k) values[r * columns + k] = static_cast<T>(first[k * block_rows + r]);
      std::fill(values + rows * columns, values + static_cast<std::size_t>(block_rows) * columns, T(0));
    };
    switch (source.storage) {
      case Storage::Float64:
        if (columns == 1) {
          std::memcpy(out, first, rows * sizeof(double));
          std::memset(out + rows * sizeof(double), 0, bytes - rows * sizeof(double));
        } else {
          convert(0.0);
        }
        break;
      case Storage::Float32: convert(0.0f); break;
      case Storage::UInt8: convert(std::uint8_t(0)); break;
      case Storage::Int32: convert(std::int32_t(0)); break;
    }
    if (!compress) return;
    LastChunk& last = last_chunks[s];
    {
      std::lock_guard<std::mutex> lock(last_chunks_mutex);
      if (last.raw == scratch.raw) {
        block.chunks[s] = last.encoded;
        return;
      }
    }
    if (!scratch.encoder) scratch.encoder = std::make_unique<ChunkEncoder>(deflate_level);
    scratch.encoder->encode(out, bytes, element, block.chunks[s]);
    std::lock_guard<std::mutex> lock(last_chunks_mutex);
    last.raw.swap(scratch.raw);  // the scratch buffer is refilled before its next use
    last.encoded = block.chunks[s];
  }

  /// Appends the chunks of `block` to every dataset (HDF5 lock held by the caller).
  void writeChunks(const Block& block) {
    for (std::size_t c = 0; c < datasets.size(); ++c) {
      const Output& out = outputs[c];
      const hsize_t columns = static_cast<hsize_t>(out.columns);
      const hsize_t new_dims[2] = {rows_written + block.rows, columns};
      const hsize_t start[2] = {rows_written, 0};
      H5::DataSet& dataset = datasets[c];
      dataset.extend(new_dims);
      const std::vector<unsigned char>& chunk = block.chunks[out.source];
      if (H5Dwrite_chunk(dataset.getId(), H5P_DEFAULT, 0, start, chunk.size(), chunk.data()) < 0)
        throw H5::Exception("H5Dwrite_chunk", "cannot write a chunk of " + dataset.getObjName());
    }
    rows_written += block.rows;
  }

  std::string target;  // the final path, for messages
  std::atomic<bool> failed{false};  // an HDF5 call on this file failed

  /// One piece of work, `lock` held on entry and on return: encodes one source of the oldest
  /// block that has one left, or writes the encoded blocks at the front of the queue to the
  /// file. False if there was nothing to do.
  bool workOnce(std::unique_lock<std::mutex>& lock, Scratch& scratch) {
    if (error) return false;
    if (!writing_file && !metadata.empty()) {
      writing_file = true;
      std::function<void()> task = std::move(metadata.front());
      metadata.pop_front();
      lock.unlock();
      std::exception_ptr failure;
      try {
        std::lock_guard<std::mutex> library(hdf5Library());
        guarded(target, failed, task);
      } catch (...) {
        failure = std::current_exception();
      }
      lock.lock();
      writing_file = false;
      if (failure && !error) error = failure;
      changed.notify_all();
      return true;
    }
    if (!writing_file && metadata.empty() && !queue.empty() && queue.front()->encoded == sources.size()) {
      writing_file = true;
      std::exception_ptr failure;
      while (!queue.empty() && queue.front()->encoded == sources.size() && !failure) {
        std::unique_ptr<Block> block = std::move(queue.front());
        queue.pop_front();
        lock.unlock();
        try {
          std::lock_guard<std::mutex> library(hdf5Library());
          guarded(target, failed, [&] { writeChunks(*block); });
        } catch (...) {
          failure = std::current_exception();
        }
        lock.lock();
        block->rows = 0;
        block->claimed = block->encoded = 0;
        spare.push_back(std::move(block));
      }
      writing_file = false;
      if (failure && !error) error = failure;
      changed.notify_all();
      return true;
    }
    for (std::unique_ptr<Block>& queued : queue) {
      Block& block = *queued;
      if (block.claimed == sources.size()) continue;
      const std::size_t s = block.claimed++;
      lock.unlock();
      std::exception_ptr failure;
      try {
        encodeSource(block, s, scratch);
      } catch (const std::exception& e) {
        failure = std::make_exception_ptr(OutputError(target, e.what()));
      }
      lock.lock();
      ++block.encoded;
      if (failure && !error) error = failure;
      changed.notify_all();
      return true;
    }
    return false;
  }

  /// Closes the datasets and the file (HDF5 lock held); a failed close leaves `h5` unfreed.
  void closeFile() {
    datasets.clear();
    scales.clear();
    if (!h5) return;
    try {
      h5->close();
    } catch (...) {
      h5.release();  // NOLINT: deliberately not destroyed (see h5)
      throw;
    }
    h5.reset();
  }

  /// Leaves a file whose writes failed open, unfreed: closing it makes HDF5 flush and
  /// truncate it again, which fails on the same full disk, and a file whose close failed
  /// crashes HDF5 when it is touched again (at the latest at exit). The library closes it,
  /// quietly, when the process ends; the temporary file's name is removed by then.
  void abandon() {
    g_abandoned = true;
    new std::vector<H5::DataSet>(std::move(datasets));  // NOLINT: deliberately not destroyed
    new std::vector<H5::DataSet>(std::move(scales));    // NOLINT: deliberately not destroyed
    datasets.clear();
    scales.clear();
    h5.release();  // NOLINT: deliberately not destroyed
  }

  void runWriter() {
    {
      std::lock_guard<std::mutex> library(hdf5Library());
      silenceHdf5();
    }
    std::unique_lock<std::mutex> lock(mutex);
    for (;;) {
      if (stop) return;
      if (!backgroundAllowed())
        changed.wait_for(lock, std::chrono::milliseconds(10));  // the flag is polled, not signalled
      else if (!workOnce(lock, background_scratch))
        changed.wait(lock);
    }
  }

  /// The run's thread joins the work until every queued block is in the file; rethrows an
  /// encoding or writing error.
  void drain() {
    std::unique_lock<std::mutex> lock(mutex);
    while (!error && (!queue.empty() || !metadata.empty() || writing_file))
      if (!workOnce(lock, caller_scratch)) changed.wait(lock);
    if (error) std::rethrow_exception(error);
  }

  /// Queues metadata work (HDF5 calls, run with the HDF5 lock held) for the background thread.
  void queueMetadata(std::function<void()> task) {
    std::lock_guard<std::mutex> lock(mutex);
    if (error) std::rethrow_exception(error);
    metadata.push_back(std::move(task));
    changed.notify_all();
  }

  /// Queues the filled block for encoding and starts filling another one. With too many blocks
  /// queued the run's thread encodes too, until the queue is short again; with the background
  /// thread not allowed to, until every queued block is in the file.
  void handOff() {
    std::unique_lock<std::mutex> lock(mutex);
    if (error) std::rethrow_exception(error);
    queue.push_back(std::move(filling));
    changed.notify_all();
    while (!error && (queue.size() > max_queued_blocks || (!backgroundAllowed() && !queue.empty())))
      if (!workOnce(lock, caller_scratch)) changed.wait(lock);
    if (error) std::rethrow_exception(error);
    if (!spare.empty()) {
      filling = std::move(spare.back());
      spare.pop_back();
    } else {
      lock.unlock();
      filling = newBlock();
    }
  }

  void stopWriter() {
    if (!thread.joinable()) return;
    {
      std::lock_guard<std::mutex> lock(mutex);
      stop = true;
    }
    changed.notify_all();
    thread.join();
  }
};

Hdf5ResultWriter::Hdf5ResultWriter(std::string path, int rows_per_block)
    : path_(std::move(path)), output_(path_), rows_per_block_(rows_per_block) {
  keepFilterMemory();
  file_ = std::make_unique<File>();
  file_->target = path_;
  std::lock_guard<std::mutex> library(hdf5Library());
  silenceHdf5();
  // The temporary file was created exclusively by output_ and is ours: truncating it harms no one.
  // The HDF5 1.8 file format (as netCDF-4 writes it): attributes above 64 kB (a long config
  // text) are stored densely.
  guarded(path_, file_->failed, [&] {
    H5::FileAccPropList access;
    access.setLibverBounds(H5F_LIBVER_V18, H5F_LIBVER_V18);
    file_->h5 = std::make_unique<H5::H5File>(temporaryPath(), H5F_ACC_TRUNC, H5::FileCreatPropList::DEFAULT, access);
  });
}

Hdf5ResultWriter::~Hdf5ResultWriter() {
  if (committed_ || !file_) return;
  file_->stopWriter();
  try {
    std::lock_guard<std::mutex> library(hdf5Library());
    if (file_->failed)
      file_->abandon();
    else
      file_->closeFile();
  } catch (...) {
  }
  output_.discard();
}

void Hdf5ResultWriter::exitIfFileAbandoned(int exit_code) {
  if (!g_abandoned.load()) return;
  std::fflush(stdout);
  std::fflush(stderr);
  std::_Exit(exit_code);  // no exit-time HDF5 cleanup: it would crash on the abandoned file
}

void Hdf5ResultWriter::limitSize(long long rows, double max_bytes, std::string what) {
  limit_rows_ = rows;
  limit_bytes_ = max_bytes;
  limit_option_ = std::move(what);
}

void Hdf5ResultWriter::begin(const ChannelLayout& layout) {
  File& f = *file_;
  const std::vector<ChannelSpec>& channels = layout.channels();
  const int time_channel = layout.find("/time");
  if (time_channel < 0 || !channels[time_channel].dimension.empty())
    throw std::logic_error("a result layout needs a /time series");

  // The groups the layout has, in the order of their first channel, and the channels chosen.
  std::vector<std::string> available;
  for (const ChannelSpec& spec : channels) {
    const std::string group = topGroupOf(spec.path);
    if (!group.empty() && std::find(available.begin(), available.end(), group) == available.end())
      available.push_back(group);
  }
  for (const std::string& group : settings_.groups)
    if (std::find(available.begin(), available.end(), group) == available.end())
      throw ConfigError((settings_.groups_origin.empty() ? "" : settings_.groups_origin + ": ") + "output.groups = [" +
                        joined(settings_.groups) + "]: this model's results have no group '" + group +
                        "'; expected 'all' or a list of: " + joined(available) + " (/time is always written)");
  std::vector<std::size_t> chosen;
  for (std::size_t c = 0; c < channels.size(); ++c) {
    const std::string group = topGroupOf(channels[c].path);
    if (static_cast<int>(c) == time_channel || settings_.groups.empty() ||
        std::find(settings_.groups.begin(), settings_.groups.end(), group) != settings_.groups.end())
      chosen.push_back(c);
  }
  std::set<std::string> time_groups;  // groups (other than the root) holding datasets: each gets a time copy
  for (std::size_t c : chosen)
    if (parentOf(channels[c].path) != "/") time_groups.insert(parentOf(channels[c].path));

  const int every = std::max(1, settings_.sample_every_steps);
  if (limit_rows_ >= 0) {
    const long long rows = limit_rows_ > 0 ? (limit_rows_ - 1) / every + 1 : 0;
    long long row_bytes = 8 * static_cast<long long>(time_groups.size() + 1);  // /time and its copies: float64
    for (std::size_t c : chosen)
      if (static_cast<int>(c) != time_channel)
        row_bytes += static_cast<long long>(channels[c].columns) * bytesOf(storageOf(channels[c].type, settings_.precision));
    const double bytes = static_cast<double>(rows) * static_cast<double>(row_bytes);
    if (bytes > limit_bytes_)
      throw ConfigError("the results would take about " + formatBytes(bytes) + " (" + std::to_string(rows) +
                        " rows x " + std::to_string(row_bytes) + " bytes, before compression), more than the limit of " +
                        formatBytes(limit_bytes_) + "; shorten simulation.duration_s, lengthen output.sample_period_s, " +
                        "write fewer output.groups, or raise " + limit_option_);
  }

  f.layout = layout;
  f.block_rows = static_cast<hsize_t>(rows_per_block_);
  if (expected_rows_ > 0) {
    // At least 8 blocks of at least 256 rows where the run has the rows: the background thread
    // encodes each block while the run fills the next, so only the last one is left at commit.
    const long long sampled = (expected_rows_ - 1) / every + 1;
    const long long blocks = std::max((sampled + rows_per_block_ - 1) / rows_per_block_,
                                      std::min<long long>(8, (sampled + 255) / 256));
    f.block_rows = static_cast<hsize_t>((sampled + blocks - 1) / blocks);
  }
  f.compress = settings_.compression;
  f.deflate_level = settings_.deflate_level;
  // At most about 64 MB of rows waiting to be encoded (at least two blocks).
  const double block_bytes = 8.0 * static_cast<double>(f.block_rows) * layout.rowSize();
  f.max_queued_blocks = static_cast<std::size_t>(std::max(2.0, 64e6 / std::max(block_bytes, 1.0)));

  // The datasets filled from the rows, in the order the setup below creates them: /time, then
  // per channel its group's copy of /time (before the group's first channel) and the channel.
  auto checkFree = [&](const std::string& path) {
    if (layout.find(path) >= 0)
      throw std::logic_error(path + ": a channel has the name of a coordinate variable the writer adds");
  };
  {
    const File::Output time_output{layout.offset(time_channel), 1, 1, Storage::Float64, 0};
    f.outputs.push_back(time_output);
    std::set<std::string> timed{"/"};
    for (std::size_t c : chosen) {
      if (static_cast<int>(c) == time_channel) continue;
      const ChannelSpec& spec = channels[c];
      const std::string group = parentOf(spec.path);
      if (timed.insert(group).second) {
        checkFree(group + "/time");
        f.outputs.push_back(time_output);
      }
      const bool table = !spec.dimension.empty();
      if (table) {
        checkFree((group == "/" ? "" : group) + "/" + spec.dimension);
        if (!layout.coordinate(spec.dimension)) throw std::logic_error(spec.path + ": no coordinate " + spec.dimension);
      }
      f.outputs.push_back({layout.offset(c), spec.columns, table ? 2 : 1, storageOf(spec.type, settings_.precision), 0});
    }
  }
  for (File::Output& out : f.outputs) {
    std::size_t s = 0;
    while (s < f.sources.size() && !(f.sources[s].offset == out.offset && f.sources[s].columns == out.columns &&
                                     f.sources[s].storage == out.storage))
      ++s;
    if (s == f.sources.size()) f.sources.push_back({out.offset, out.columns, out.storage});
    out.source = static_cast<int>(s);
  }

  // The file's datasets, attributes and dimension scales: the background thread's first work,
  // done while the run computes its first rows (HDF5 lock held; failures end as OutputError).
  const OutputSettings settings = settings_;
  f.metadata.push_back([&f, settings, chosen, time_channel] {
    const ChannelLayout& layout = f.layout;
    const std::vector<ChannelSpec>& channels = layout.channels();
    // An extendible (time) or (time × columns) dataset, chunked a block at a time. The property
    // lists are made once; only the chunk shape changes between datasets.
    H5::DSetCreatPropList properties;
    properties.setFillTime(H5D_FILL_TIME_NEVER);  // every chunk is written whole: no fill pass
    if (settings.compression) {
      properties.setShuffle();
      properties.setDeflate(settings.deflate_level);
    }
    H5::DSetAccPropList access;
    access.setChunkCache(0, 0, 1.0);  // whole chunks go straight to the file, not via a cache copy
    auto createSeries = [&](const std::string& path, Storage storage, int columns, bool table) {
      const int rank = table ? 2 : 1;
      const hsize_t dims[2] = {0, static_cast<hsize_t>(columns)};
      const hsize_t max_dims[2] = {H5S_UNLIMITED, static_cast<hsize_t>(columns)};
      const hsize_t chunk[2] = {f.block_rows, static_cast<hsize_t>(columns)};
      H5::DataSpace space(rank, dims, max_dims);
      properties.setChunk(rank, chunk);
      H5::DataSet dataset = f.h5->createDataSet(path, nativeType(storage), space, properties, access);
      f.datasets.push_back(dataset);
      return dataset;
    };
    auto timeScale = [&](const std::string& path) {
      H5::DataSet time = createSeries(path, Storage::Float64, 1, false);
      const ChannelSpec& spec = channels[time_channel];
      writeStringAttribute(time, "units", spec.unit);
      writeStringAttribute(time, "long_name", spec.description);
      writeStringAttribute(time, "standard_name", "time");
      writeStringAttribute(time, "axis", "T");
      if (H5DSset_scale(time.getId(), "time") < 0) throw H5::Exception("H5DSset_scale", "cannot make " + path + " a dimension scale");
      return time;
    };
    // Every dataset's scales, attached in this order, written once at the end.
    DimensionScaleLinks links;
    // Root /time, then per group its time copy and coordinates, made on the group's first dataset.
    std::map<std::string, H5::DataSet> group_time;
    std::map<std::string, H5::DataSet> group_coordinate;  // "<group>/<dimension>"
    group_time["/"] = timeScale("/time");
    auto coordinateScale = [&](const std::string& group, const std::string& dimension) {
      const std::string path = (group == "/" ? "" : group) + "/" + dimension;
      auto found = group_coordinate.find(path);
      if (found != group_coordinate.end()) return found->second;
      const Coordinate& c = *layout.coordinate(dimension);
      const hsize_t size[1] = {static_cast<hsize_t>(c.size())};
      H5::DataSpace space(1, size);
      H5::DataSet dataset;
      if (!c.numbers.empty()) {
        dataset = f.h5->createDataSet(path, H5::PredType::NATIVE_INT32, space);
        const std::vector<std::int32_t> values(c.numbers.begin(), c.numbers.end());
        dataset.write(values.data(), H5::PredType::NATIVE_INT32);
      } else {
        H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
        type.setCset(H5T_CSET_UTF8);
        dataset = f.h5->createDataSet(path, type, space);
        std::vector<const char*> labels;
        for (const std::string& label : c.labels) labels.push_back(label.c_str());
        dataset.write(labels.data(), type);
      }
      writeStringAttribute(dataset, "long_name", c.long_name);
      writeStringAttribute(dataset, "units", "1");
      if (H5DSset_scale(dataset.getId(), dimension.c_str()) < 0)
        throw H5::Exception("H5DSset_scale", "cannot make " + path + " a dimension scale");
      f.scales.push_back(dataset);
      group_coordinate[path] = dataset;
      return dataset;
    };
    for (std::size_t c : chosen) {
      if (static_cast<int>(c) == time_channel) continue;
      const ChannelSpec& spec = channels[c];
      const std::string group = parentOf(spec.path);
      f.openGroup(group);
      if (!group_time.count(group)) group_time[group] = timeScale(group + "/time");
      const Storage storage = storageOf(spec.type, settings.precision);
      const bool table = !spec.dimension.empty();
      H5::DataSet dataset = createSeries(spec.path, storage, spec.columns, table);
      writeStringAttribute(dataset, "units", spec.unit);
      writeStringAttribute(dataset, "long_name", spec.description);
      writeStringAttribute(dataset, "description", spec.description);
      if (!spec.flag_meanings.empty()) {
        std::string meanings;
        for (const std::string& m : spec.flag_meanings) meanings += (meanings.empty() ? "" : " ") + flagWord(m);
        const hsize_t count[1] = {spec.flag_meanings.size()};
        std::vector<double> values(spec.flag_meanings.size());
        for (std::size_t k = 0; k < values.size(); ++k) values[k] = static_cast<double>(k);
        // The values in the dataset's own type (HDF5 converts from double).
        H5::Attribute attribute = dataset.createAttribute("flag_values", nativeType(storage), H5::DataSpace(1, count));
        attribute.write(H5::PredType::NATIVE_DOUBLE, values.data());
        writeStringAttribute(dataset, "flag_meanings", meanings);
      }
      links.attach(dataset.getId(), table ? 2 : 1, 0, group_time[group].getId());
      if (table) links.attach(dataset.getId(), 2, 1, coordinateScale(group, spec.dimension).getId());
    }
    links.write();
    for (auto& entry : group_time) f.scales.push_back(entry.second);
    if (f.datasets.size() != f.outputs.size()) throw H5::Exception("begin", "the datasets do not match the rows' layout");
  });
  f.last_chunks.resize(f.sources.size());
  f.filling = f.newBlock();
  f.background_allowed = background_allowed_;
  f.thread = std::thread([&f] { f.runWriter(); });
}

void Hdf5ResultWriter::appendRow(const double* row) {
  File& f = *file_;
  ++rows_seen_;
  if (rows_to_skip_ > 0) {  // rows 0, N, 2N, … are written
    --rows_to_skip_;
    return;
  }
  rows_to_skip_ = std::max(1, settings_.sample_every_steps) - 1;
  const int size = f.layout.rowSize();
  double* column = f.filling->values.get() + f.filling->rows;
  for (int k = 0; k < size; ++k, column += f.block_rows) *column = row[k];
  if (++f.filling->rows == f.block_rows) f.handOff();
}

void Hdf5ResultWriter::setAttribute(const std::string& group, const std::string& name, const std::string& value) {
  File& f = *file_;
  f.queueMetadata([&f, group, name, value] {
    H5::Group g = f.openGroup(group);
    writeStringAttribute(g, name, value);
  });
}

void Hdf5ResultWriter::setAttribute(const std::string& group, const std::string& name,
                                    const std::vector<double>& value, const std::string& unit) {
  File& f = *file_;
  f.queueMetadata([&f, group, name, value, unit] {
    H5::Group g = f.openGroup(group);
    const hsize_t dims[1] = {value.size()};
    H5::DataSpace space = value.size() == 1 ? H5::DataSpace(H5S_SCALAR) : H5::DataSpace(1, dims);
    H5::Attribute attribute = g.createAttribute(name, H5::PredType::NATIVE_DOUBLE, space);
    attribute.write(H5::PredType::NATIVE_DOUBLE, value.data());
    if (!unit.empty()) writeStringAttribute(g, name + "_units", unit);
  });
}

void Hdf5ResultWriter::commit() {
  File& f = *file_;
  if (f.filling && f.filling->rows > 0) f.handOff();
  f.drain();
  f.stopWriter();
  {
    std::lock_guard<std::mutex> library(hdf5Library());
    // Flush first: a flush that fails (full disk) leaves the file valid, to be discarded by
    // the destructor; a close that fails would not.
    guarded(path_, file_->failed, [&] { f.h5->flush(H5F_SCOPE_GLOBAL); });
    guarded(path_, file_->failed, [&] { f.closeFile(); });
  }
  // rename(2) replaces an earlier result atomically; nothing is removed first, so a failure
  // anywhere before this line leaves an earlier complete file as it was.
  output_.commit();
  committed_ = true;
}

}  // namespace locosim
