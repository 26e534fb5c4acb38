// DQN model and trainer-state files (see output/model_file.hpp).
#include "output/model_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "output/atomic_file.hpp"

namespace swarmhh::sim::output {

std::string model_file_path(const std::string &dir, unsigned robot_id)
{
    return dir + "/robot_" + std::to_string(robot_id) + ".nnmb";
}

std::string trainer_file_path(const std::string &dir, unsigned robot_id)
{
    return dir + "/robot_" + std::to_string(robot_id) + ".ddqn";
}

void write_bytes_file(const std::string &path, const std::vector<std::uint8_t> &bytes)
{
    const size_t slash = path.rfind('/');
    const std::string dir = slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
    const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
    write_file_atomic(dir, name, std::string(bytes.begin(), bytes.end()));
}

std::optional<std::vector<std::uint8_t>> read_bytes_file(const std::string &path, std::string &why)
{
    std::FILE *f = std::fopen(path.c_str(), "rb");
    if (f == nullptr) {
        why = std::string("cannot read: ") + std::strerror(errno);
        return std::nullopt;
    }
    std::vector<std::uint8_t> bytes;
    std::uint8_t chunk[1 << 16];
    std::size_t got = 0;
    while ((got = std::fread(chunk, 1, sizeof chunk, f)) > 0) bytes.insert(bytes.end(), chunk, chunk + got);
    const bool bad = std::ferror(f) != 0;
    const int err = errno;
    std::fclose(f);
    if (bad) {
        why = std::string("cannot read: ") + std::strerror(err);
        return std::nullopt;
    }
    return bytes;
}

namespace {

const char *kind_text(unsigned kind)
{
    return kind == NN_BLOB_TARGET_HEURISTICS ? "heuristics" : kind == NN_BLOB_TARGET_ACTIONS ? "action bins" : "?";
}

}  // namespace

ModelRead read_model_file(const std::string &path, const nn_blob_identity_t &expected)
{
    ModelRead out;
    std::string why;
    std::optional<std::vector<std::uint8_t>> bytes = read_bytes_file(path, why);
    if (!bytes) {
        out.error = "model " + path + ": " + why;
        return out;
    }
    // nn_blob_parse wants a 4-byte aligned blob: copy into words.
    std::vector<std::uint32_t> words((bytes->size() + 3) / 4 + 1, 0u);
    std::memcpy(words.data(), bytes->data(), bytes->size());
    nn_net_t net;
    nn_blob_header_t h{};
    const std::vector<std::uint8_t> &b = *bytes;
    const nn_blob_status_t st =
        nn_blob_parse(reinterpret_cast<const std::uint8_t *>(words.data()), b.size(), &expected, &net, &h);
    if (st != NN_BLOB_OK) {
        std::string problem = nn_blob_status_str(st);
        // These come after the structure and the CRC passed: the header's fields (nn_blob.h's table) are sound.
        const auto u16 = [&b](size_t at) { return static_cast<unsigned>(b[at] | b[at + 1] << 8); };
        if (st == NN_BLOB_ERR_TARGET || st == NN_BLOB_ERR_KIND) {
            const unsigned tlen = u16(42);
            problem = "trained for " + std::string(kind_text(b[21])) + " '" +
                      std::string(reinterpret_cast<const char *>(b.data()) + 64, tlen) + "', the run's robots choose among " +
                      kind_text(expected.target_kind) + " '" + expected.target + "'";
        } else if (st == NN_BLOB_ERR_IO_SHAPE) {
            problem = "a network of " + std::to_string(u16(24)) + " inputs and " + std::to_string(u16(24 + 2 * b[20])) +
                      " outputs, the run's robots need " + std::to_string(expected.n_in) + " and " +
                      std::to_string(expected.n_out);
        }
        out.error = "model " + path + ": " + problem;
        return out;
    }
    out.sequence = static_cast<std::uint32_t>(b[16] | b[17] << 8 | b[18] << 16) | static_cast<std::uint32_t>(b[19]) << 24;
    out.blob = std::move(*bytes);
    return out;
}

}  // namespace swarmhh::sim::output
