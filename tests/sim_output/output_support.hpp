// Shared helpers for the output tests: a scratch folder, whole-file reads,
// CSV rows, and quiet configurations with chosen start poses. Include it
// after every other header (see cmocka below).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

// The SIL tests' helpers (quiet_config, run_until, constant_wheels,
// kVmaxWheel); it includes cmocka last, after <ios>, whose fail() clashes
// with cmocka's macro, so this header too goes after every other header.
#include "sil_support.hpp"

namespace out_test {

using namespace swarmhh::sim;
namespace fs = std::filesystem;

// A fresh folder under the system temp dir, removed when it goes out of scope.
class ScratchDir {
public:
    ScratchDir()
    {
        std::string templ = (fs::temp_directory_path() / "swarmhh_out_XXXXXX").string();
        if (mkdtemp(templ.data()) == nullptr) fail_msg("mkdtemp failed");
        path_ = templ;
    }
    ~ScratchDir()
    {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    ScratchDir(const ScratchDir &) = delete;
    ScratchDir &operator=(const ScratchDir &) = delete;
    const std::string &str() const { return path_; }
    std::string operator/(const std::string &name) const { return path_ + "/" + name; }

private:
    std::string path_;
};

inline std::string read_file(const std::string &path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) fail_msg("cannot read %s", path.c_str());
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

inline bool exists(const std::string &path) { return fs::exists(path); }

// Every file name in `dir` (not recursive), sorted.
inline std::vector<std::string> list_dir(const std::string &dir)
{
    std::vector<std::string> names;
    for (const auto &e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

inline std::vector<std::string> split(const std::string &s, char sep)
{
    std::vector<std::string> out;
    std::string cur;
    for (char c : s) {
        if (c == sep) {
            out.push_back(cur);
            cur.clear();
        } else {
            cur += c;
        }
    }
    out.push_back(cur);
    return out;
}

// CSV lines split into fields; the header is row 0.
inline std::vector<std::vector<std::string>> read_csv(const std::string &path)
{
    std::vector<std::vector<std::string>> rows;
    std::istringstream in(read_file(path));
    std::string line;
    while (std::getline(in, line)) rows.push_back(split(line, ','));
    return rows;
}

inline double num(const std::string &s) { return std::strtod(s.c_str(), nullptr); }

using sil::constant_wheels;
using sil::kVmaxWheel;
using sil::quiet_config;
using sil::narrow_gaps_config;
using sil::run_until;

inline void assert_near(double a, double b, double tol)
{
    if (!(std::fabs(a - b) <= tol)) fail_msg("%.9g is not within %.3g of %.9g", a, tol, b);
}

}  // namespace out_test
