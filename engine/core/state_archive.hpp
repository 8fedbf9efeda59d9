#pragma once
// One binary archive that both writes and reads, so each piece of state is described once
// (`ar.io(x)` stores x when saving and fills it when loading). Little-endian host layout, as written.
#include <cstdint>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/input_error.hpp"

namespace cellsim {

class StateArchive {
public:
    static StateArchive writer() { return StateArchive(true, {}); }
    // A writer that fills `buffer` from its start, keeping its capacity (a state captured every sample
    // reuses the previous one's memory instead of growing a new buffer through a dozen reallocations).
    static StateArchive writer(std::vector<std::uint8_t> buffer) {
        buffer.clear();
        return StateArchive(true, std::move(buffer));
    }
    static StateArchive reader(std::vector<std::uint8_t> bytes, std::string source) {
        StateArchive a(false, std::move(bytes));
        a.source_ = std::move(source);
        return a;
    }
    bool saving() const { return saving_; }
    const std::vector<std::uint8_t>& bytes() const { return bytes_; }
    std::vector<std::uint8_t> release() && { return std::move(bytes_); }
    bool atEnd() const { return pos_ == bytes_.size(); }

    template <class T>
    void io(T& v) requires std::is_arithmetic_v<T> { ioPod(v); }
    template <class T>
    void io(std::vector<T>& v) requires std::is_arithmetic_v<T> {
        std::uint64_t n = v.size();
        io(n);
        if (!saving_) {
            // The count is checked against the bytes left before it is multiplied: a count near 2^64 / 8 from
            // a damaged file would wrap n * sizeof(T) round to a small number (found by fuzz_state).
            if (n > (bytes_.size() - pos_) / sizeof(T)) fail("truncated (an array longer than the data it holds)");
            v.resize(n);
        }
        if (n == 0) return;
        if (saving_) {
            const auto* p = reinterpret_cast<const std::uint8_t*>(v.data());
            bytes_.insert(bytes_.end(), p, p + n * sizeof(T));
        } else {
            std::memcpy(v.data(), bytes_.data() + pos_, n * sizeof(T));
            pos_ += n * sizeof(T);
        }
    }
    void io(std::string& s) {
        std::vector<char> c(s.begin(), s.end());
        io(c);
        if (!saving_) s.assign(c.begin(), c.end());
    }
    void io(bool& b) {
        std::uint8_t v = b ? 1 : 0;
        io(v);
        b = v != 0;
    }
    // A plain struct of numbers (Measurements, FreshReference), stored byte for byte.
    template <class T>
    void ioPod(T& v) requires std::is_trivially_copyable_v<T> {
        if (saving_) {
            const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
            bytes_.insert(bytes_.end(), p, p + sizeof(T));
        } else {
            need(sizeof(T));
            std::memcpy(&v, bytes_.data() + pos_, sizeof(T));
            pos_ += sizeof(T);
        }
    }
    // Checks a value that must match on load (particle counts, names); fails with both values.
    template <class T>
    void expect(const T& actual, const char* what) {
        T stored = actual;
        io(stored);
        if (!saving_ && stored != actual) fail(std::string(what) + " differs from the scene's");
    }
    [[noreturn]] void fail(const std::string& what) const { throw InputError(source_ + ": state file: " + what); }

private:
    StateArchive(bool saving, std::vector<std::uint8_t> bytes) : saving_(saving), bytes_(std::move(bytes)) {}
    void need(std::uint64_t n) const {
        if (pos_ + n > bytes_.size() || pos_ + n < pos_) fail("truncated (needs more data than it holds)");
    }
    bool saving_;
    std::vector<std::uint8_t> bytes_;
    std::size_t pos_ = 0;
    std::string source_;
};

// FNV-1a, 64 bit: the state file checksum and the state hash of the determinism test.
inline std::uint64_t fnv1a64(const std::uint8_t* p, std::size_t n) {
    std::uint64_t h = 14695981039346656037ull;
    for (std::size_t i = 0; i < n; ++i) {
        h ^= p[i];
        h *= 1099511628211ull;
    }
    return h;
}

}  // namespace cellsim
