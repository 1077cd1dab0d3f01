#include "fog/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "fog/io.hpp"
#include "fog/value.hpp"

namespace fog::sweep {

Shard parse_shard(const std::string& text) {
  auto slash = text.find('/');
  const std::string allowed = "i/N with integers 0 <= i < N <= 1000000";
  if (slash == std::string::npos) throw ParamError("shard", allowed, text);
  try {
    size_t p1 = 0, p2 = 0;
    std::string a = text.substr(0, slash), b = text.substr(slash + 1);
    long i = std::stol(a, &p1), n = std::stol(b, &p2);
    if (p1 != a.size() || p2 != b.size() || n < 1 || n > 1000000 || i < 0 || i >= n)
      throw ParamError("shard", allowed, text);
    return {i, n};
  } catch (const std::logic_error&) {
    throw ParamError("shard", allowed, text);
  }
}

std::string to_string(const Shard& s) { return std::to_string(s.index) + "/" + std::to_string(s.count); }

std::pair<long, long> shard_range(long n, const Shard& s) {
  // floor(i n / N) without overflow for n, N <= ~1e9
  auto cut = [&](long i) { return static_cast<long>((static_cast<__int128>(i) * n) / s.count); };
  return {cut(s.index), cut(s.index + 1)};
}

double Axis::at(long i) const {
  if (steps <= 1) return from;
  if (i == steps - 1) return to;
  return from + (to - from) * (static_cast<double>(i) / static_cast<double>(steps - 1));
}

std::pair<double, double> Grid2D::at(long index) const {
  long i1 = index / a2.steps, i2 = index % a2.steps;
  return {a1.at(i1), a2.at(i2)};
}

int resolve_threads(int requested) {
  if (requested > 0) return requested;
  unsigned h = std::thread::hardware_concurrency();
  return h == 0 ? 1 : static_cast<int>(h);
}

std::string shard_header(const SweepSpec& spec) {
  std::string h = spec.comments;
  if (spec.shard.count > 1) h += "# shard = " + to_string(spec.shard) + "\n";
  return h + spec.columns;
}

namespace {

std::uint64_t fnv1a(const std::string& s, std::uint64_t h = 1469598103934665603ULL) {
  for (unsigned char ch : s) {
    h ^= ch;
    h *= 1099511628211ULL;
  }
  return h;
}

std::string fingerprint(const SweepSpec& spec) {
  std::ostringstream o;
  o << std::hex << fnv1a(shard_header(spec) + "\nN=" + std::to_string(spec.n_points));
  return o.str();
}

const char* kMagic = "fog-sweep-checkpoint 2";

/// A checkpoint that is not this run's or is damaged: bad input (exit 2), never propagated.
class CheckpointError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

std::string hex64(std::uint64_t h) {
  std::ostringstream o;
  o << std::hex << h;
  return o.str();
}

// The checksum of one record: FNV-1a over the fingerprint, the index and the row bytes (so a
// row cannot be edited, or moved to another index or another run, without detection).
std::string record_sum(const std::string& fp, long idx, const std::string& row) {
  return hex64(fnv1a(row, fnv1a(fp + " " + std::to_string(idx) + "\n")));
}

// Checkpoint: magic line, "fingerprint <hex>", "range <begin> <end>", then records
// "<index> <nbytes> <checksum>\n<bytes>".
void write_checkpoint(const std::string& path, const std::string& fp, long begin, long end,
                      const std::vector<std::string>& rows, const std::vector<char>& have) {
  std::string s = std::string(kMagic) + "\nfingerprint " + fp + "\nrange " + std::to_string(begin) + " " +
                  std::to_string(end) + "\n";
  for (size_t k = 0; k < rows.size(); ++k)
    if (have[k]) {
      long idx = begin + static_cast<long>(k);
      s += std::to_string(idx) + " " + std::to_string(rows[k].size()) + " " + record_sum(fp, idx, rows[k]) + "\n" + rows[k];
    }
  write_file_atomic(path, s);
}

long load_checkpoint(const std::string& path, const std::string& fp, long begin, long end,
                     std::vector<std::string>& rows, std::vector<std::atomic<char>>& done) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return 0;
  std::stringstream buf;
  buf << in.rdbuf();
  std::string s = buf.str();
  std::istringstream is(s);
  std::string line;
  auto bad = [&](const std::string& why) {
    return CheckpointError("checkpoint " + path + " " + why + "; delete it to start afresh (or pass --checkpoint none)");
  };
  if (!std::getline(is, line)) throw bad("is empty");
  if (line == "fog-sweep-checkpoint 1") throw bad("has the old format without row checksums");
  if (line != kMagic) throw bad("is not a fog sweep checkpoint");
  std::string key, val;
  if (!(is >> key >> val) || key != "fingerprint") throw bad("is damaged (no fingerprint)");
  if (val != fp) throw bad("belongs to a different run (parameters, grid or shard differ)");
  long b = 0, e = 0;
  if (!(is >> key >> b >> e) || key != "range" || b != begin || e != end) throw bad("has a different grid range");
  is.get();  // newline
  // every record is verified before any is used: a damaged file contributes nothing
  std::vector<std::pair<long, std::string>> recs;
  while (true) {
    long idx;
    size_t n;
    std::string sum;
    if (!(is >> idx)) {
      if (!is.eof()) throw bad("is damaged (record header)");
      break;
    }
    if (!(is >> n >> sum)) throw bad("is damaged (record header)");
    if (is.get() != '\n') throw bad("is damaged (record header)");
    if (idx < begin || idx >= end) throw bad("has an index outside the range");
    std::string r(n, '\0');
    if (n && !is.read(&r[0], static_cast<std::streamsize>(n))) throw bad("is damaged (truncated record)");
    if (sum != record_sum(fp, idx, r))
      throw bad("is corrupted: the row of point " + std::to_string(idx) + " does not match its checksum");
    recs.emplace_back(idx, std::move(r));
  }
  long loaded = 0;
  for (auto& [idx, r] : recs) {
    size_t k = static_cast<size_t>(idx - begin);
    if (!done[k].load()) {
      rows[k] = std::move(r);
      done[k].store(1);
      ++loaded;
    }
  }
  return loaded;
}

struct Runner {
  const SweepSpec& spec;
  long begin, end;
  std::vector<std::string> rows;
  std::vector<std::atomic<char>> done;
  std::atomic<long> next{0};
  std::atomic<long> n_done{0};
  std::atomic<bool> stop{false};
  std::mutex mu;
  std::condition_variable cv;
  std::exception_ptr error;
  std::vector<long> todo;

  Runner(const SweepSpec& s, long b, long e)
      : spec(s), begin(b), end(e), rows(static_cast<size_t>(e - b)), done(static_cast<size_t>(e - b)) {
    for (auto& d : done) d.store(0);
  }

  void worker() {
    while (!stop.load()) {
      long k = next.fetch_add(1);
      if (k >= static_cast<long>(todo.size())) break;
      long idx = todo[static_cast<size_t>(k)];
      try {
        std::string r = spec.point(idx);
        size_t slot = static_cast<size_t>(idx - begin);
        rows[slot] = std::move(r);
        done[slot].store(1, std::memory_order_release);
        n_done.fetch_add(1);
      } catch (...) {
        std::lock_guard<std::mutex> lk(mu);
        if (!error) error = std::current_exception();
        stop.store(true);
      }
      cv.notify_all();
    }
    cv.notify_all();
  }
};

std::string checkpoint_path(const SweepSpec& spec) {
  if (spec.checkpoint == "none") return "";
  if (!spec.checkpoint.empty()) return spec.checkpoint;
  if (spec.output == "-" || spec.output.empty()) return "";
  return spec.output + ".ckpt";
}

void validate(const SweepSpec& spec) {
  if (spec.n_points < 0) throw ParamError("grid size", ">= 0", std::to_string(spec.n_points));
  if (!spec.point) throw std::invalid_argument("sweep: no per-point function");
  if (spec.shard.count < 1 || spec.shard.index < 0 || spec.shard.index >= spec.shard.count)
    throw ParamError("shard", "i/N with 0 <= i < N", to_string(spec.shard));
  if (!(spec.checkpoint_interval_s > 0)) throw ParamError("checkpoint-every", "> 0 s", fmt_double(spec.checkpoint_interval_s));
  if (spec.columns.empty() || spec.columns.back() != '\n') throw std::invalid_argument("sweep: column line must end in newline");
}

// Computes all rows of the shard into r.rows (resuming from ckpt if given).
void compute(Runner& r, const std::string& ckpt, int threads, SweepReport& rep) {
  const SweepSpec& spec = r.spec;
  std::string fp = fingerprint(spec);
  if (!ckpt.empty()) rep.resumed = load_checkpoint(ckpt, fp, r.begin, r.end, r.rows, r.done);
  for (long i = r.begin; i < r.end; ++i)
    if (!r.done[static_cast<size_t>(i - r.begin)].load()) r.todo.push_back(i);
  rep.total = r.end - r.begin;
  rep.threads = threads;
  rep.checkpoint = ckpt;
  if (spec.progress && rep.resumed > 0)
    std::fprintf(stderr, "%s: resumed %ld of %ld points from %s\n", spec.label.c_str(), rep.resumed, rep.total,
                 ckpt.c_str());
  Progress prog(spec.label, rep.total, 1.0, spec.progress);
  auto t0 = std::chrono::steady_clock::now();
  auto last_ckpt = t0;
  std::vector<std::thread> pool;
  int nt = std::max(1, std::min<int>(threads, static_cast<int>(std::max<size_t>(1, r.todo.size()))));
  for (int t = 0; t < nt; ++t) pool.emplace_back([&r] { r.worker(); });
  auto snapshot = [&]() {
    std::vector<char> have(r.rows.size());
    std::vector<std::string> copy(r.rows.size());
    for (size_t k = 0; k < r.rows.size(); ++k)
      if (r.done[k].load(std::memory_order_acquire)) {
        have[k] = 1;
        copy[k] = r.rows[k];
      }
    write_checkpoint(ckpt, fp, r.begin, r.end, copy, have);
  };
  while (true) {
    {
      std::unique_lock<std::mutex> lk(r.mu);
      r.cv.wait_for(lk, std::chrono::milliseconds(100));
    }
    long d = r.n_done.load();
    prog.update(rep.resumed + d);
    bool finished = d >= static_cast<long>(r.todo.size()) || r.stop.load();
    auto now = std::chrono::steady_clock::now();
    if (!ckpt.empty() && !finished &&
        std::chrono::duration<double>(now - last_ckpt).count() >= spec.checkpoint_interval_s) {
      snapshot();
      last_ckpt = now;
    }
    if (finished) break;
  }
  for (auto& t : pool) t.join();
  rep.computed = r.n_done.load();
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (r.error) {
    if (!ckpt.empty()) snapshot();
    std::rethrow_exception(r.error);
  }
  // the last loop iteration printed the final progress line (done == total)
}

}  // namespace

SweepReport run_sweep(const SweepSpec& spec) {
  validate(spec);
  auto [b, e] = shard_range(spec.n_points, spec.shard);
  Runner r(spec, b, e);
  SweepReport rep;
  std::string ckpt = checkpoint_path(spec);
  // before any computation: an unwritable output or checkpoint is bad input, not a failure at the end
  if (!(spec.output == "-" || spec.output.empty())) require_writable(spec.output, "output (-o)");
  if (!ckpt.empty()) require_writable(ckpt, "checkpoint");
  compute(r, ckpt, resolve_threads(spec.threads), rep);
  std::string header = shard_header(spec);
  if (spec.output == "-" || spec.output.empty()) {
    std::cout << header;
    for (auto& s : r.rows) std::cout << s;
    std::cout.flush();
  } else {
    AtomicFile f(spec.output);
    f.stream() << header;
    for (auto& s : r.rows) f.stream() << s;
    f.commit();
  }
  if (!ckpt.empty()) std::remove(ckpt.c_str());
  return rep;
}

std::string run_sweep_to_string(const SweepSpec& spec) {
  validate(spec);
  auto [b, e] = shard_range(spec.n_points, spec.shard);
  Runner r(spec, b, e);
  SweepReport rep;
  compute(r, "", resolve_threads(spec.threads), rep);
  std::string s = shard_header(spec);
  for (auto& x : r.rows) s += x;
  return s;
}

void merge_shards(const std::vector<std::string>& inputs, const std::string& output) {
  if (inputs.empty()) throw std::invalid_argument("merge: no input files");
  struct Part {
    std::string comments, columns, rows, file;
    long index = -1, count = -1;
  };
  std::vector<Part> parts;
  for (const auto& file : inputs) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw std::invalid_argument("merge: cannot read " + file);
    Part p;
    p.file = file;
    std::string line;
    bool in_header = true;
    while (std::getline(in, line)) {
      if (in.eof() && line.empty()) break;
      std::string l = line + "\n";
      if (in_header) {
        if (!l.empty() && l[0] == '#') {
          if (l.rfind("# shard = ", 0) == 0) {
            try {
              Shard s = parse_shard(line.substr(10));
              p.index = s.index;
              p.count = s.count;
            } catch (const std::exception&) {
              throw std::invalid_argument("merge: bad shard line in " + file + ": " + line);
            }
          } else {
            p.comments += l;
          }
        } else {
          p.columns = l;
          in_header = false;
        }
      } else {
        p.rows += l;
      }
    }
    if (p.columns.empty()) throw std::invalid_argument("merge: " + file + " has no column line");
    if (p.count < 0)
      throw std::invalid_argument("merge: " + file + " is not a shard (no '# shard = i/N' line; write shards with --shard i/N)");
    parts.push_back(std::move(p));
  }
  const Part& first = parts[0];
  std::map<long, const Part*> by_index;
  for (const auto& p : parts) {
    if (p.comments != first.comments || p.columns != first.columns)
      throw std::invalid_argument("merge: header of " + p.file + " differs from that of " + first.file +
                               " (different parameters or columns)");
    if (p.count != first.count)
      throw std::invalid_argument("merge: " + p.file + " is shard of " + std::to_string(p.count) + ", " + first.file +
                               " of " + std::to_string(first.count));
    if (!by_index.emplace(p.index, &p).second)
      throw std::invalid_argument("merge: shard " + std::to_string(p.index) + "/" + std::to_string(p.count) +
                               " given twice (" + p.file + ")");
  }
  for (long i = 0; i < first.count; ++i)
    if (!by_index.count(i))
      throw std::invalid_argument("merge: shard " + std::to_string(i) + "/" + std::to_string(first.count) + " is missing");
  std::string out = first.comments + first.columns;
  for (auto& kv : by_index) out += kv.second->rows;
  if (output == "-" || output.empty()) {
    std::cout << out;
    std::cout.flush();
  } else {
    write_file_atomic(output, out);
  }
}

}  // namespace fog::sweep
