// Tests of fog/sweep.hpp: shard arithmetic, deterministic ordering, checkpoint/resume, merge.
// The per-point functions here are synthetic (their rows are known in closed form), so every
// expected output is written independently of the sweep machinery.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <unistd.h>

#include "fog/sweep.hpp"
#include "fog/value.hpp"

using namespace fog::sweep;

namespace {

std::string rows_of(long i) {
  // a variable number of rows per point (0..2), content a pure function of i
  std::string s;
  for (long k = 0; k < i % 3; ++k) s += std::to_string(i) + "," + std::to_string(i * i + k) + "\n";
  return s;
}

std::string expected(long n, long b, long e, const std::string& header) {
  std::string s = header;
  for (long i = b; i < e; ++i) s += rows_of(i);
  (void)n;
  return s;
}

SweepSpec spec(long n) {
  SweepSpec s;
  s.n_points = n;
  s.comments = "# test sweep\n# n = " + std::to_string(n) + "\n";
  s.columns = "index,value\n";
  s.point = [](long i) { return rows_of(i); };
  s.progress = false;
  return s;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string tmp(const std::string& name) {
  return (std::string(::testing::TempDir()) + "fog_sweep_" + std::to_string(::getpid()) + "_" + name);
}

}  // namespace

TEST(Sweep, ParseShard) {
  Shard s = parse_shard("3/8");
  EXPECT_EQ(s.index, 3);
  EXPECT_EQ(s.count, 8);
  for (const char* bad : {"8/8", "-1/4", "1/0", "a/b", "1", "1/2x", ""})
    EXPECT_THROW(parse_shard(bad), fog::ParamError) << bad;
}

TEST(Sweep, ShardsPartitionTheGrid) {
  for (long n : {0L, 1L, 7L, 100L, 1001L}) {
    for (long N : {1L, 2L, 3L, 16L, 250L}) {
      long next = 0;
      for (long i = 0; i < N; ++i) {
        auto [b, e] = shard_range(n, {i, N});
        EXPECT_EQ(b, next);
        EXPECT_LE(b, e);
        EXPECT_LE(e - b, n / N + 1);
        next = e;
      }
      EXPECT_EQ(next, n);
    }
  }
}

TEST(Sweep, AxisAndGrid2D) {
  Axis a{-2, 0, 5};
  EXPECT_EQ(a.at(0), -2);
  EXPECT_EQ(a.at(4), 0);
  EXPECT_DOUBLE_EQ(a.at(2), -1);
  Grid2D g{{0, 1, 3}, {10, 20, 2}};
  EXPECT_EQ(g.size(), 6);
  EXPECT_EQ(g.at(0), std::make_pair(0.0, 10.0));
  EXPECT_EQ(g.at(1), std::make_pair(0.0, 20.0));
  EXPECT_EQ(g.at(5), std::make_pair(1.0, 20.0));
}

TEST(Sweep, OutputIndependentOfThreads) {
  SweepSpec s = spec(503);
  std::string want = expected(503, 0, 503, s.comments + s.columns);
  for (int t : {1, 2, 3, 7, 16}) {
    s.threads = t;
    EXPECT_EQ(run_sweep_to_string(s), want) << t << " threads";
  }
}

TEST(Sweep, ShardFilesMergeToWholeRun) {
  SweepSpec s = spec(100);
  std::string whole = tmp("whole.csv");
  s.output = whole;
  s.threads = 2;
  run_sweep(s);
  std::vector<std::string> parts;
  for (long i = 3; i >= 0; --i) {  // reverse order on purpose
    SweepSpec p = spec(100);
    p.shard = {i, 4};
    p.output = tmp("part" + std::to_string(i) + ".csv");
    p.threads = static_cast<int>(i) + 1;
    run_sweep(p);
    auto [b, e] = shard_range(100, p.shard);
    EXPECT_EQ(slurp(p.output), expected(100, b, e, p.comments + "# shard = " + std::to_string(i) + "/4\n" + p.columns));
    parts.push_back(p.output);
  }
  std::string merged = tmp("merged.csv");
  merge_shards(parts, merged);
  EXPECT_EQ(slurp(merged), slurp(whole));
  EXPECT_EQ(slurp(whole), expected(100, 0, 100, s.comments + s.columns));
  // missing / repeated shard, different header
  EXPECT_THROW(merge_shards({parts[0], parts[1], parts[2]}, merged + "x"), std::invalid_argument);
  EXPECT_THROW(merge_shards({parts[0], parts[0], parts[1], parts[2], parts[3]}, merged + "x"), std::invalid_argument);
  SweepSpec other = spec(100);
  other.comments = "# another run\n";
  other.shard = {0, 4};
  other.output = tmp("other0.csv");
  run_sweep(other);
  EXPECT_THROW(merge_shards({other.output, parts[0], parts[1], parts[2]}, merged + "x"), std::invalid_argument);
  for (auto& p : parts) std::remove(p.c_str());
  std::remove(whole.c_str());
  std::remove(merged.c_str());
  std::remove(other.output.c_str());
}

// A run that fails midway keeps a checkpoint; the rerun computes only the missing points and
// produces exactly the uninterrupted output.
TEST(Sweep, CheckpointResumeAfterFailure) {
  const long n = 400;
  std::string out = tmp("resume.csv");
  std::remove((out + ".ckpt").c_str());
  SweepSpec s = spec(n);
  s.output = out;
  s.threads = 2;
  s.checkpoint_interval_s = 0.05;
  std::atomic<long> calls{0};
  s.point = [&](long i) {
    if (calls.fetch_add(1) >= 250) throw std::runtime_error("simulated crash");
    std::this_thread::sleep_for(std::chrono::microseconds(200));
    return rows_of(i);
  };
  EXPECT_THROW(run_sweep(s), std::runtime_error);
  EXPECT_FALSE(std::ifstream(out).good()) << "no output may appear for an unfinished run";
  ASSERT_TRUE(std::ifstream(out + ".ckpt").good()) << "checkpoint kept after the failure";
  std::atomic<long> second{0};
  s.point = [&](long i) {
    second.fetch_add(1);
    return rows_of(i);
  };
  SweepReport rep = run_sweep(s);
  EXPECT_GT(rep.resumed, 100);
  EXPECT_EQ(rep.resumed + rep.computed, n);
  EXPECT_EQ(second.load(), rep.computed);
  EXPECT_EQ(slurp(out), expected(n, 0, n, s.comments + s.columns));
  EXPECT_FALSE(std::ifstream(out + ".ckpt").good()) << "checkpoint removed after success";
  std::remove(out.c_str());
}

TEST(Sweep, ForeignCheckpointRefused) {
  std::string out = tmp("foreign.csv");
  SweepSpec s = spec(50);
  s.output = out;
  s.checkpoint_interval_s = 0.01;
  std::atomic<long> calls{0};
  s.point = [&](long i) {
    if (calls.fetch_add(1) >= 20) throw std::runtime_error("stop");
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    return rows_of(i);
  };
  s.threads = 1;
  EXPECT_THROW(run_sweep(s), std::runtime_error);
  ASSERT_TRUE(std::ifstream(out + ".ckpt").good());
  SweepSpec t = spec(50);
  t.comments = "# different parameters\n";
  t.output = out;
  try {
    run_sweep(t);
    FAIL() << "a checkpoint of another run was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("different run"), std::string::npos) << e.what();
  }
  std::remove((out + ".ckpt").c_str());
}

TEST(Sweep, BadSpecRejected) {
  SweepSpec s = spec(10);
  s.shard = {2, 2};
  EXPECT_THROW(run_sweep_to_string(s), fog::ParamError);
  s = spec(10);
  s.checkpoint_interval_s = 0;
  EXPECT_THROW(run_sweep_to_string(s), fog::ParamError);
  s = spec(-1);
  EXPECT_THROW(run_sweep_to_string(s), fog::ParamError);
}
