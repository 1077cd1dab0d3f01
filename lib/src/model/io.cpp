#include "fog/io.hpp"

#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <stdexcept>
#include <unistd.h>

namespace fog {

void require_writable(const std::string& path, const std::string& what) {
  if (path.empty()) throw OutputError("cannot write " + what + ": empty path");
  struct stat st;
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    throw OutputError("cannot write " + what + " " + path + ": is a directory");
  std::string probe = path + ".tmp." + std::to_string(::getpid()) + ".probe";
  int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
  if (fd < 0) throw OutputError("cannot write " + what + " " + path + ": " + std::strerror(errno));
  ::close(fd);
  ::unlink(probe.c_str());
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  tmp_ = path_ + ".tmp." + std::to_string(::getpid());
  out_.open(tmp_, std::ios::out | std::ios::trunc);
  if (!out_) throw OutputError("cannot write " + path_ + ": " + std::strerror(errno));
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::remove(tmp_.c_str());
  }
}

void AtomicFile::commit() {
  out_.flush();
  if (!out_) throw OutputError("write failed: " + tmp_ + " (disk full?)");
  out_.close();
  int fd = ::open(tmp_.c_str(), O_RDONLY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0)
    throw OutputError("cannot rename " + tmp_ + " to " + path_ + ": " + std::strerror(errno));
  committed_ = true;
}

void write_file_atomic(const std::string& path, const std::string& text) {
  AtomicFile f(path);
  f.stream() << text;
  f.commit();
}

ParamList param_list(const IPParams& p) {
  ParamList l = {{"model", "inverted_pendulum"}, {"g", p.g.text()},         {"l", p.l.text()},
                 {"m", p.m.text()},              {"theta_reset", p.theta_reset.text()},
                 {"f1", p.f1.text()},            {"f2", p.f2.text()},       {"tau_l", p.tau_l.text()},
                 {"tau_r", p.tau_r.text()},      {"phi", p.phi.text()},     {"hip_rule", to_string(p.hip_rule)},
                 {"theta_h", fmt_double(p.theta_h_approx())},              {"clock", to_string(p.clock)}};
  return l;
}

ParamList param_list(const BipedParams& p) {
  ParamList l = param_list(p.ip);
  l[0].second = "biped";
  l.push_back({"omega2_0", p.omega2_0.text()});
  l.push_back({"swing_angle", to_string(p.swing)});
  if (p.stance != StepModel::small_angle) l.push_back({"stance_model", to_string(p.stance)});  // absent: ip
  return l;
}

std::string csv_param_header(const std::string& command, const ParamList& params) {
  std::string s = "# fog-toolkit 0.1.0: " + command + "\n";
  for (const auto& kv : params) s += "# " + kv.first + " = " + kv.second + "\n";
  return s;
}

Progress::Progress(std::string label, long total, double interval_s, bool enabled)
    : label_(std::move(label)), total_(total), interval_(interval_s), enabled_(enabled) {
  start_ = last_ = std::chrono::steady_clock::now();
}

void Progress::update(long done) {
  if (!enabled_ || (done >= total_ && printed_final_)) return;
  if (done >= total_) printed_final_ = true;
  auto now = std::chrono::steady_clock::now();
  double since = std::chrono::duration<double>(now - last_).count();
  if (since < interval_ && done < total_) return;
  last_ = now;
  double el = std::chrono::duration<double>(now - start_).count();
  double eta = done > 0 ? el * double(total_ - done) / double(done) : 0.0;
  std::fprintf(stderr, "%s: %ld/%ld (%.1f%%), elapsed %.1fs, ETA %.1fs\n", label_.c_str(), done, total_,
               total_ ? 100.0 * double(done) / double(total_) : 100.0, el, eta);
}

void Progress::finish() { update(total_); }

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> f;
  std::string cur;
  for (char ch : line) {
    if (ch == ',') {
      f.push_back(cur);
      cur.clear();
    } else if (ch != '\r') {
      cur += ch;
    }
  }
  f.push_back(cur);
  return f;
}

std::string fmt_double(double x) {
  char buf[40];
  auto res = std::to_chars(buf, buf + sizeof buf, x);  // shortest text that round-trips
  return std::string(buf, res.ptr);
}

}  // namespace fog
