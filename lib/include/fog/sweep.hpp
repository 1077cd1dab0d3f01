// fog/sweep.hpp -- deterministic, multi-threaded, shardable, resumable parameter sweeps.
//
// A sweep is a grid of N points numbered 0..N-1 and a PURE per-point function that turns a
// grid index into zero or more complete CSV rows (each ending in '\n'). The machinery:
//
//   * threads:  std::thread workers pull indices from a shared counter; every result is stored
//               in the slot of its index and the output is written in index order, so the
//               bytes written do not depend on the number of threads or on scheduling.
//   * shards:   --shard i/N computes the contiguous slice [floor(i*N_pts/N), floor((i+1)*N_pts/N))
//               of the grid (shard_range(), a pure function of the index). A shard's file is the
//               whole run's comment header + "# shard = i/N" + the column line + its rows;
//               merge_shards() checks that the headers agree and that the shards are exactly
//               0..N-1, drops the shard line and concatenates, giving byte-for-byte the output
//               of the unsharded run. Suited to a cluster job array (SLURM_ARRAY_TASK_ID).
//   * checkpoint: every `checkpoint_interval_s` seconds the completed points (index + rows)
//               are written atomically (fog::write_file_atomic) to `checkpoint` (default
//               "<output>.ckpt"). A run started again with the same spec (same header, grid size
//               and shard; checked through a fingerprint) reloads them and computes only the
//               rest, so a run killed at any moment (even kill -9) resumes to the same output.
//               The checkpoint is deleted once the output is committed.
//   * output:   written atomically (fog::AtomicFile); "-" writes to stdout (no checkpoint).
//   * progress: "label: done/total, elapsed, ETA" on stderr (fog::Progress).
//
// Example (a 2D (tau_l, tau_r) sweep):
//     fog::sweep::Grid2D g{{0, 5, 101}, {10, 60, 201}};
//     fog::sweep::SweepSpec s;
//     s.n_points = g.size();
//     s.comments = fog::csv_param_header("my-sweep", params);   // every parameter recorded
//     s.columns = "index,tau_l,tau_r,value\n";
//     s.point = [&](long i) { auto [a, b] = g.at(i); return std::to_string(i) + "," + ... + "\n"; };
//     s.output = "out.csv"; s.shard = fog::sweep::parse_shard("3/16"); s.threads = 0;
//     fog::sweep::run_sweep(s);
// The per-point function must be thread-safe and deterministic (same rows for the same index).
// By convention the first CSV column is the grid index.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace fog::sweep {

/// Shard i of N (0 <= i < N). The default {0, 1} is the whole grid.
struct Shard {
  long index = 0;
  long count = 1;
};
/// Parses "i/N" (0 <= i < N <= 1e6); throws fog::ParamError("shard", ...) otherwise.
Shard parse_shard(const std::string& text);
std::string to_string(const Shard& s);
/// The half-open range [begin, end) of grid indices in shard s of a grid of n points.
std::pair<long, long> shard_range(long n, const Shard& s);

/// A 1D axis: `steps` values from `from` to `to` inclusive (steps == 1: just `from`).
struct Axis {
  double from = 0, to = 1;
  long steps = 2;
  double at(long i) const;
};
/// A 2D grid, index = i1 * a2.steps + i2 (row-major; the second axis varies fastest).
struct Grid2D {
  Axis a1, a2;
  long size() const { return a1.steps * a2.steps; }
  std::pair<double, double> at(long index) const;
};

struct SweepSpec {
  long n_points = 0;                       ///< grid size N (the whole grid, not the shard)
  std::function<std::string(long)> point;  ///< grid index -> CSV rows; pure and thread-safe
  std::string comments;                    ///< "# ..." lines (parameters), written first
  std::string columns;                     ///< the column line, e.g. "index,phi,w\n"
  std::string output = "-";                ///< output path, "-" = stdout
  Shard shard;
  int threads = 0;                         ///< 0 = std::thread::hardware_concurrency()
  std::string checkpoint;                  ///< "" = "<output>.ckpt" (none for stdout); "none" disables
  double checkpoint_interval_s = 5.0;
  bool progress = true;                    ///< progress with ETA on stderr
  std::string label = "sweep";
};

struct SweepReport {
  long total = 0;     ///< points in this shard
  long resumed = 0;   ///< points loaded from a checkpoint
  long computed = 0;  ///< points computed in this run
  int threads = 1;
  double seconds = 0; ///< wall time
  std::string checkpoint;  ///< checkpoint path used ("" if none)
};

/// Runs the sweep (see the header comment). Rethrows the first exception of a worker (the
/// checkpoint written so far is kept). Throws std::runtime_error on a checkpoint that does not
/// belong to this run (different parameters, grid or shard): delete it or use another path.
SweepReport run_sweep(const SweepSpec& spec);

/// The complete text a run of `spec` would write (header + rows), computed in memory with
/// `threads` threads and no checkpoint; for tests and small sweeps.
std::string run_sweep_to_string(const SweepSpec& spec);

/// Joins shard files (any order) into `output` (atomic; "-" = stdout). Throws
/// std::runtime_error naming the problem if the headers differ, a shard is missing or repeated,
/// or a file is not a shard file.
void merge_shards(const std::vector<std::string>& inputs, const std::string& output);

/// Header text of a shard: comments + "# shard = i/N\n" (when N > 1) + columns.
std::string shard_header(const SweepSpec& spec);

/// Number of worker threads actually used for a request (0 = all cores, at least 1).
int resolve_threads(int requested);

}  // namespace fog::sweep
