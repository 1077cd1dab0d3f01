// sweep_flags.hpp -- the flags every sharded grid sweep of `fog` shares (--out, --shard,
// --threads, --checkpoint, --checkpoint-every, --quiet) and their validation.
#pragma once

#include <string>

#include "cli.hpp"
#include "fog/sweep.hpp"

namespace fog::cli {
namespace {

struct SweepFlags {
  std::string out = "-";
  std::string shard = "0/1";
  int threads = 0;
  std::string checkpoint;
  double checkpoint_every = 5.0;
  bool quiet = false;
};

inline void add_sweep_flags(CLI::App& sub, SweepFlags& f) {
  sub.add_option("-o,--out", f.out, "output CSV path ('-' = stdout; written atomically)")->capture_default_str();
  sub.add_option("--shard", f.shard, "compute only shard i/N of the grid (join with `fog merge-shards`)")
      ->capture_default_str();
  sub.add_option("--threads", f.threads, "worker threads (0 = all cores); output does not depend on it")
      ->capture_default_str();
  sub.add_option("--checkpoint", f.checkpoint,
                 "checkpoint file (default <out>.ckpt; 'none' disables); a rerun resumes from it");
  add_finite(sub, "--checkpoint-every", f.checkpoint_every, "seconds between checkpoint writes, > 0");
  sub.add_flag("-q,--quiet", f.quiet, "no progress on stderr");
}

inline void apply_sweep_flags(const SweepFlags& f, sweep::SweepSpec& s) {
  if (f.threads < 0 || f.threads > 4096) throw ParamError("threads", "[0, 4096]", std::to_string(f.threads));
  if (!(f.checkpoint_every > 0)) throw ParamError("checkpoint-every", "> 0 s", fmt_double(f.checkpoint_every));
  s.output = f.out;
  s.shard = sweep::parse_shard(f.shard);
  s.threads = f.threads;
  s.checkpoint = f.checkpoint;
  s.checkpoint_interval_s = f.checkpoint_every;
  s.progress = !f.quiet;
}

}  // namespace
}  // namespace fog::cli
