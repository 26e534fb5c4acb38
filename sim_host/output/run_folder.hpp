// A run's output folder as one consistent set or none. The run writes into
// a hidden sibling of --out (".<name>.partial-<pid>"); when it is complete,
// complete.json (the completion marker: program, version, every file with
// its size) is written last and the folder is renamed to --out in one step.
// A folder that already holds files is refused unless the caller asked to
// replace it, and then it is replaced whole: the old and the new folder are
// exchanged atomically (Linux renameat2 RENAME_EXCHANGE; elsewhere two
// renames, with a moment in which --out does not exist), and the old one is
// removed. A run that is stopped or fails removes its temporary folder; one
// killed outright (SIGKILL, power loss) leaves only the hidden sibling, never
// a half-written --out. Readers treat a folder without complete.json as not
// a finished run.
#pragma once

#include <stdexcept>
#include <string>

namespace swarmhh::sim::output {

// The completion marker's file name.
inline constexpr const char *kCompleteMarker = "complete.json";

// A problem with --out that the user can fix (exit status 2): the message
// is a sentence naming the flag.
class RunFolderError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// "" if `out` may receive a run, else why not: it is a file, it already
// holds files and `replace` is false, it names no folder ("." "..", "/"), or
// it is the working folder or one of its parents (even with `replace`).
std::string run_folder_problem(const std::string &out, bool replace);

class RunFolder {
public:
    // Creates --out's parent folders and the temporary sibling; throws
    // RunFolderError (with a sentence) if either cannot be created.
    RunFolder(std::string out, bool replace);
    ~RunFolder();  // removes the temporary folder unless committed
    RunFolder(const RunFolder &) = delete;
    RunFolder &operator=(const RunFolder &) = delete;

    // Where the run writes its files.
    const std::string &temp_dir() const { return temp_; }
    const std::string &out_dir() const { return out_; }
    // Write the completion marker and move the folder into place (replacing
    // the old one when allowed); throws std::runtime_error on failure.
    void commit();
    // Remove the temporary folder and everything in it.
    void discard();

private:
    std::string out_;
    std::string temp_;
    bool replace_;
    bool done_ = false;
};

}  // namespace swarmhh::sim::output
