// A run's output folder as one consistent set or none (run_folder.hpp).
#include "output/run_folder.hpp"

#include <fcntl.h>
#include <stdio.h>  // renameat2 (glibc >= 2.28, _GNU_SOURCE)
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <vector>

#include "output/atomic_file.hpp"
#include "output/format.hpp"
#include "output/run_info.hpp"

namespace swarmhh::sim::output {
namespace fs = std::filesystem;
namespace {

// --out without a trailing slash, so its sibling and parent are well defined.
fs::path normal(const std::string &out)
{
    fs::path p = fs::path(out).lexically_normal();
    if (!p.has_filename() && p.has_parent_path()) p = p.parent_path();
    return p;
}

// Whether `p`, resolved, is the working folder or one of its parents:
// replacing it would delete the folder the caller stands in (--out "$PWD").
bool holds_current_folder(const fs::path &p)
{
    std::error_code ec;
    const fs::path cwd = fs::current_path(ec);
    if (ec) return false;
    const fs::path target = fs::weakly_canonical(fs::absolute(p, ec), ec);
    if (ec) return false;
    auto parts = [](const fs::path &q) {
        std::vector<fs::path> v;
        for (const fs::path &e : q)
            if (!e.empty()) v.push_back(e);  // not a trailing separator's empty element
        return v;
    };
    const std::vector<fs::path> t = parts(target), c = parts(cwd);
    return t.size() <= c.size() && std::equal(t.begin(), t.end(), c.begin());
}

std::string sentence_of(const std::error_code &ec)
{
    std::string m = ec.message();
    if (!m.empty()) m[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(m[0])));
    return m;
}

bool exchange_paths(const std::string &a, const std::string &b)
{
#if defined(__linux__) && defined(RENAME_EXCHANGE)
    return renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0;
#else
    (void)a;
    (void)b;
    errno = ENOSYS;
    return false;
#endif
}

}  // namespace

std::string run_folder_problem(const std::string &out, bool replace)
{
    const fs::path p = normal(out);
    if (p.empty() || p.filename().empty() || p.filename() == "." || p.filename() == "..")
        return "--out: " + out + " is not a folder a run can replace; name a folder (e.g. runs/latest)";
    std::error_code ec;
    if (holds_current_folder(p))
        return "--out: " + out + " is the current folder or holds it, which a run never replaces; name a folder "
               "inside it (e.g. runs/latest)";
    const fs::file_status st = fs::symlink_status(p, ec);
    if (ec || !fs::exists(st)) return "";
    if (!fs::is_directory(st))
        return "--out: " + out + " exists and is not a folder; choose another --out";
    if (fs::directory_iterator(p, ec) == fs::directory_iterator()) return "";  // empty (or unreadable: found later)
    if (replace) return "";
    return "--out: " + out + " already holds files (an earlier run?); pass --replace to replace that folder "
           "whole, or choose another --out";
}

RunFolder::RunFolder(std::string out, bool replace) : out_(normal(out).string()), replace_(replace)
{
    const fs::path p(out_);
    const fs::path parent = p.has_parent_path() ? p.parent_path() : fs::path(".");
    std::error_code ec;
    fs::create_directories(parent, ec);
    if (ec)
        throw RunFolderError("--out: cannot create the folder " + parent.string() + " (" + sentence_of(ec) +
                             "); choose another --out");
    temp_ = (parent / ("." + p.filename().string() + ".partial-" + std::to_string(getpid()))).string();
    fs::remove_all(temp_, ec);  // a leftover of a killed run with our pid
    if (!fs::create_directory(temp_, ec) || ec)
        throw RunFolderError("--out: cannot write in the folder " + parent.string() + " (" +
                             sentence_of(ec ? ec : std::error_code(errno, std::generic_category())) +
                             "); choose another --out");
}

RunFolder::~RunFolder() { discard(); }

void RunFolder::discard()
{
    if (done_) return;
    std::error_code ec;
    fs::remove_all(temp_, ec);  // best effort: nothing to report on the way out
    done_ = true;
}

void RunFolder::commit()
{
    if (done_) throw std::logic_error("RunFolder::commit after commit or discard: " + out_);
    // The marker lists every file with its size: a reader can tell the set
    // is whole and that nothing was mixed into it.
    std::vector<std::pair<std::string, uintmax_t>> files;
    for (const auto &e : fs::directory_iterator(temp_)) files.emplace_back(e.path().filename().string(), e.file_size());
    std::sort(files.begin(), files.end());
    Json list = Json::object();
    for (const auto &[name, bytes] : files) list[name] = bytes;
    const Json marker{{"program", "swarmhh-sim"}, {"version", program_version()}, {"complete", true}, {"files", list}};
    write_file_atomic(temp_, kCompleteMarker, marker.dump(2) + "\n");

    // Into place: rename(2) replaces a missing or empty folder atomically.
    if (std::rename(temp_.c_str(), out_.c_str()) == 0) {
        done_ = true;
        return;
    }
    const int rename_errno = errno;
    if (!replace_ || (rename_errno != ENOTEMPTY && rename_errno != EEXIST))
        throw std::runtime_error("cannot move the finished run into " + out_ + ": " + std::strerror(rename_errno) +
                                 (rename_errno == ENOTEMPTY || rename_errno == EEXIST
                                      ? " (it gained files while the run ran; pass --replace to replace it)"
                                      : ""));
    std::error_code ec;
    if (exchange_paths(temp_, out_)) {  // temp_ now holds the old run
        fs::remove_all(temp_, ec);
        done_ = true;
        return;
    }
    // No atomic exchange here: set the old folder aside, then move in.
    const std::string old = temp_ + ".old";
    if (std::rename(out_.c_str(), old.c_str()) != 0)
        throw std::runtime_error("cannot replace " + out_ + ": " + std::strerror(errno));
    if (std::rename(temp_.c_str(), out_.c_str()) != 0) {
        const int e = errno;
        std::rename(old.c_str(), out_.c_str());  // put the old run back
        throw std::runtime_error("cannot replace " + out_ + ": " + std::strerror(e));
    }
    fs::remove_all(old, ec);
    done_ = true;
}

}  // namespace swarmhh::sim::output
