// Atomic output files: every file is written under a temporary name in its
// final folder and renamed into place only once it is complete, so a run
// that crashes or is killed never leaves a half-written file that looks
// finished (at worst a ".<name>.partial" file). rename(2) within one folder
// replaces the target atomically on POSIX file systems.
#pragma once

#include <cstdio>
#include <string>

namespace swarmhh::sim::output {

// A final path and its temporary sibling. Whoever writes the temporary file
// (this library, cairo, LCM's eventlog) calls commit() when it is complete;
// if commit() never happens the destructor removes the temporary file.
class AtomicPath {
public:
    AtomicPath(const std::string &dir, const std::string &name);
    ~AtomicPath();
    AtomicPath(const AtomicPath &) = delete;
    AtomicPath &operator=(const AtomicPath &) = delete;

    const std::string &final_path() const { return final_; }
    const std::string &temp_path() const { return temp_; }
    bool committed() const { return committed_; }
    // Rename the temporary file to the final name. Throws std::runtime_error
    // (naming the file) if the rename fails.
    void commit();
    // Remove the temporary file, if any, without committing.
    void discard();

private:
    std::string final_;
    std::string temp_;
    bool committed_ = false;
};

// A stdio file written through an AtomicPath.
class AtomicFile {
public:
    // Opens the temporary file for writing; throws std::runtime_error if it
    // cannot.
    AtomicFile(const std::string &dir, const std::string &name);
    ~AtomicFile();
    AtomicFile(const AtomicFile &) = delete;
    AtomicFile &operator=(const AtomicFile &) = delete;

    std::FILE *get() { return f_; }
    void write(const std::string &s);
    // Push buffered bytes to the temporary file; throws on a write error.
    void flush();
    // Flush, close and check for write errors, then rename into place.
    void commit();
    const std::string &final_path() const { return path_.final_path(); }

private:
    AtomicPath path_;
    std::FILE *f_ = nullptr;
};

// Write `bytes` to dir/name atomically.
void write_file_atomic(const std::string &dir, const std::string &name, const std::string &bytes);

}  // namespace swarmhh::sim::output
