// Atomic output files: write under a temporary name, rename when complete.
#include "output/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace swarmhh::sim::output {
namespace {

std::string join_path(const std::string &dir, const std::string &name)
{
    if (dir.empty()) return name;
    return dir.back() == '/' ? dir + name : dir + "/" + name;
}

[[noreturn]] void fail(const std::string &what, const std::string &path)
{
    throw std::runtime_error(what + " " + path + ": " + std::strerror(errno));
}

}  // namespace

AtomicPath::AtomicPath(const std::string &dir, const std::string &name)
    : final_(join_path(dir, name)), temp_(join_path(dir, "." + name + ".partial"))
{
}

AtomicPath::~AtomicPath() { discard(); }

void AtomicPath::commit()
{
    if (committed_) return;
    if (std::rename(temp_.c_str(), final_.c_str()) != 0) fail("cannot rename into place", final_);
    committed_ = true;
}

void AtomicPath::discard()
{
    if (!committed_) std::remove(temp_.c_str());  // may not exist: nothing to report
}

AtomicFile::AtomicFile(const std::string &dir, const std::string &name) : path_(dir, name)
{
    f_ = std::fopen(path_.temp_path().c_str(), "wb");
    if (f_ == nullptr) fail("cannot write", path_.temp_path());
}

AtomicFile::~AtomicFile()
{
    if (f_ != nullptr) std::fclose(f_);
    // path_'s destructor removes the uncommitted temporary file.
}

void AtomicFile::write(const std::string &s)
{
    if (f_ == nullptr) throw std::logic_error("AtomicFile::write after commit: " + path_.final_path());
    if (!s.empty() && std::fwrite(s.data(), 1, s.size(), f_) != s.size()) fail("cannot write", path_.temp_path());
}

void AtomicFile::flush()
{
    if (f_ != nullptr && std::fflush(f_) != 0) fail("cannot write", path_.temp_path());
}

void AtomicFile::commit()
{
    if (f_ == nullptr) return;
    const bool bad = std::fflush(f_) != 0 || std::ferror(f_) != 0;
    const bool close_bad = std::fclose(f_) != 0;
    f_ = nullptr;
    if (bad || close_bad) fail("cannot write", path_.temp_path());
    path_.commit();
}

void write_file_atomic(const std::string &dir, const std::string &name, const std::string &bytes)
{
    AtomicFile f(dir, name);
    f.write(bytes);
    f.commit();
}

}  // namespace swarmhh::sim::output
