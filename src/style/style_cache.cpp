#include "style/style_cache.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <utility>
#include <vector>

#include "engine/content_hash.hpp"
#include "io/image_io.hpp"
#include "io/partial_file.hpp"

namespace fs = std::filesystem;

namespace analogies {
namespace {

constexpr char kMagic[8] = {'a', 'n', 'a', 'l', 'o', 'g', 'y', 'M'};
constexpr uint32_t kFileFormat = 1;  // the layout around the model's bytes

struct FileHeader {
    char magic[8];
    uint32_t file_format;
    uint32_t model_format;
    StyleModelKey key;
    uint64_t model_bytes;
};
static_assert(sizeof(FileHeader) == 48, "the header is written as it is in memory");

std::string systemReason() { return std::strerror(errno); }

void writeAll(int fd, const std::string& path, const void* data, size_t bytes) {
    const auto* p = static_cast<const uint8_t*>(data);
    while (bytes > 0) {
        const ssize_t n = ::write(fd, p, bytes);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) throw fileError(path, "cannot write: " + systemReason());
        p += n;
        bytes -= static_cast<size_t>(n);
    }
}

// Writes through a buffer, hashing what it writes. Throws IoError naming the file.
class FileSink : public ModelSink {
public:
    FileSink(int fd, std::string path) : fd_(fd), path_(std::move(path)) { buffer_.reserve(kBuffer); }
    void write(const void* data, size_t bytes) override {
        hash_.add(data, bytes);
        written_ += bytes;
        const auto* p = static_cast<const uint8_t*>(data);
        if (buffer_.size() + bytes > kBuffer) flush();
        if (bytes >= kBuffer) return writeAll(fd_, path_, p, bytes);
        buffer_.insert(buffer_.end(), p, p + bytes);
    }
    void flush() {
        writeAll(fd_, path_, buffer_.data(), buffer_.size());
        buffer_.clear();
    }
    uint64_t checksum() const { return hash_.value(); }
    uint64_t written() const { return written_; }

private:
    static constexpr size_t kBuffer = size_t{1} << 20;
    int fd_;
    std::string path_;
    std::vector<uint8_t> buffer_;
    uint64_t written_ = 0;
    ContentHash hash_;
};

// Reads the next `limit` bytes of a file and no more, hashing what it reads; large reads go
// straight to their destination.
class FileSource : public ModelSource {
public:
    FileSource(int fd, uint64_t limit) : fd_(fd), left_(limit), unread_(limit) {}
    void read(void* data, size_t bytes) override {
        if (bytes > left_) throw ModelFormatError("truncated");
        auto* p = static_cast<uint8_t*>(data);
        left_ -= bytes;
        while (bytes > 0) {
            if (at_ == filled_ && bytes >= kBuffer) {
                readAll(p, bytes);
                hash_.add(p, bytes);
                return;
            }
            if (at_ == filled_) refill();
            const size_t take = std::min(bytes, filled_ - at_);
            std::memcpy(p, buffer_ + at_, take);
            hash_.add(p, take);
            at_ += take;
            p += take;
            bytes -= take;
        }
    }
    size_t remaining() const override { return left_; }
    uint64_t checksum() const { return hash_.value(); }

private:
    static constexpr size_t kBuffer = size_t{64} << 10;
    void readAll(uint8_t* p, size_t bytes) {
        unread_ -= bytes;
        while (bytes > 0) {
            const ssize_t n = ::read(fd_, p, bytes);
            if (n < 0 && errno == EINTR) continue;
            if (n < 0) throw ModelFormatError("unreadable: " + systemReason());
            if (n == 0) throw ModelFormatError("truncated");
            p += n;
            bytes -= static_cast<size_t>(n);
        }
    }
    void refill() {
        ssize_t n;
        do n = ::read(fd_, buffer_, std::min<uint64_t>(kBuffer, unread_));
        while (n < 0 && errno == EINTR);
        if (n < 0) throw ModelFormatError("unreadable: " + systemReason());
        if (n == 0) throw ModelFormatError("truncated");
        unread_ -= static_cast<uint64_t>(n);
        at_ = 0;
        filled_ = static_cast<size_t>(n);
    }
    int fd_;
    uint64_t left_;    // bytes the reader may still ask for
    uint64_t unread_;  // bytes of the limit not yet taken from the file
    uint8_t buffer_[kBuffer];
    size_t at_ = 0, filled_ = 0;
    ContentHash hash_;
};

class Descriptor {
public:
    explicit Descriptor(int fd) : fd_(fd) {}
    ~Descriptor() {
        if (fd_ >= 0) ::close(fd_);
    }
    Descriptor(const Descriptor&) = delete;
    Descriptor& operator=(const Descriptor&) = delete;
    int get() const { return fd_; }
    int release() { return std::exchange(fd_, -1); }

private:
    int fd_;
};

bool readWhole(int fd, void* data, size_t bytes) {
    FileSource source(fd, bytes);
    try {
        source.read(data, bytes);
        return true;
    } catch (const ModelFormatError&) {
        return false;
    }
}

std::string envOrEmpty(const char* name) {
    const char* value = std::getenv(name);
    return value ? value : "";
}

}  // namespace

StyleCache::StyleCache(std::string folder, Note note, uint64_t budget_bytes)
    : folder_(std::move(folder)), note_(std::move(note)), budget_bytes_(budget_bytes) {}

std::string StyleCache::defaultFolder() {
    if (const std::string own = envOrEmpty("ANALOGIES_CACHE"); !own.empty()) return own;
    // A relative path is ignored, as the XDG Base Directory spec says.
    if (const std::string xdg = envOrEmpty("XDG_CACHE_HOME"); !xdg.empty() && xdg[0] == '/') return xdg + "/analogies";
    if (const std::string home = envOrEmpty("HOME"); !home.empty()) return home + "/.cache/analogies";
    return "";
}

std::string StyleCache::pathFor(const StyleModelKey& key) const {
    char name[40];
    std::snprintf(name, sizeof name, "style-%016llx.model", static_cast<unsigned long long>(key.digest()));
    return (fs::path(folder_) / name).string();
}

std::unique_ptr<StyleModel> StyleCache::find(const StyleModelKey& key) {
    if (folder_.empty()) return nullptr;
    const std::string path = pathFor(key);
    // O_NONBLOCK: a FIFO put in the file's place must not hang the run (it is refused below).
    Descriptor fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK));
    if (fd.get() < 0) return nullptr;  // not kept yet (or unreadable: built and kept anew)
    auto rebuilt = [&](const std::string& why) -> std::unique_ptr<StyleModel> {
        note_("style cache: " + path + " " + why + "; preparing the style again");
        return nullptr;
    };
    struct stat st {};
    if (::fstat(fd.get(), &st) != 0 || !S_ISREG(st.st_mode)) return rebuilt("is not a regular file");
    FileHeader header{};
    if (static_cast<uint64_t>(st.st_size) < sizeof header + sizeof(uint64_t) ||
        !readWhole(fd.get(), &header, sizeof header) || std::memcmp(header.magic, kMagic, sizeof kMagic) != 0)
        return rebuilt("is not a style model");
    if (header.file_format != kFileFormat || header.model_format != kStyleModelFormat)
        return rebuilt("is from another version");
    if (header.key != key) return rebuilt("holds another style");
    if (header.model_bytes != static_cast<uint64_t>(st.st_size) - sizeof header - sizeof(uint64_t))
        return rebuilt("is damaged (its size is wrong)");
    try {
        FileSource source(fd.get(), header.model_bytes);
        auto model = std::make_unique<StyleModel>(StyleModel::read(source));
        if (source.remaining() != 0) return rebuilt("is damaged (bytes left over)");
        uint64_t checksum = 0;
        if (!readWhole(fd.get(), &checksum, sizeof checksum) || checksum != source.checksum())
            return rebuilt("is damaged (its checksum does not match)");
        ::futimens(fd.get(), nullptr);  // used now: the last to be removed over the budget
        return model;
    } catch (const ModelFormatError& e) {
        return rebuilt(std::string("is damaged (") + e.what() + ")");
    }
}

void StyleCache::keep(const StyleModelKey& key, const StyleModel& model) {
    if (cannot_write_ || folder_.empty()) return;
    const std::string path = pathFor(key);
    std::string partial;
    try {
        std::error_code ec;
        // Only a folder made here is made private: --style-cache may name one the user owns.
        if (fs::create_directories(folder_, ec)) ::chmod(folder_.c_str(), 0700);
        if (ec) throw fileError(folder_, "cannot create the folder: " + ec.message());
        partial = createPartialFile(path);
        Descriptor fd(::open(partial.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC));
        if (fd.get() < 0) throw fileError(partial, "cannot open: " + systemReason());
        // The header goes in last, once the model's length is known: a file cut short in any
        // way fails its checks.
        FileHeader header{};
        if (::lseek(fd.get(), sizeof header, SEEK_SET) < 0) throw fileError(partial, "cannot seek: " + systemReason());
        FileSink sink(fd.get(), partial);
        model.write(sink);
        sink.flush();
        const uint64_t checksum = sink.checksum();
        writeAll(fd.get(), partial, &checksum, sizeof checksum);
        std::memcpy(header.magic, kMagic, sizeof kMagic);
        header.file_format = kFileFormat;
        header.model_format = kStyleModelFormat;
        header.key = key;
        header.model_bytes = sink.written();
        if (::pwrite(fd.get(), &header, sizeof header, 0) != static_cast<ssize_t>(sizeof header))
            throw fileError(partial, "cannot write: " + systemReason());
        if (::close(fd.release()) != 0) throw fileError(partial, "cannot write: " + systemReason());
        if (::rename(partial.c_str(), path.c_str()) != 0) throw fileError(path, "cannot rename into place: " + systemReason());
    } catch (const std::exception& e) {  // IoError, or the system's: a cache never fails a run
        if (!partial.empty()) ::unlink(partial.c_str());
        cannot_write_ = true;
        note_(std::string("style cache: ") + e.what() + "; styles will be prepared anew each run");
        return;
    }
    removeOverBudget(path);
}

// Kept models by last use, oldest first, are removed until the rest fit the budget (the one just
// kept stays); partial files of runs that were killed go too.
void StyleCache::removeOverBudget(const std::string& kept) {
    struct Entry {
        fs::path path;
        fs::file_time_type used;
        uint64_t bytes;
    };
    std::vector<Entry> models;
    uint64_t total = 0;
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(folder_, ec)) {
        const std::string name = e.path().filename().string();
        if (name.rfind(".style-", 0) == 0 && name.find(".partial-") != std::string::npos) {
            const std::string final_name = name.substr(1, name.find(".partial-") - 1) + ".model";
            for (const Leftover& left : leftoverPartials((fs::path(folder_) / final_name).string()))
                if (!left.writer_alive) fs::remove(left.path, ec);
            continue;
        }
        if (name.rfind("style-", 0) != 0 || e.path().extension() != ".model" || !e.is_regular_file(ec)) continue;
        const uint64_t bytes = e.file_size(ec);
        models.push_back({e.path(), e.last_write_time(ec), bytes});
        total += bytes;
    }
    std::sort(models.begin(), models.end(), [](const Entry& a, const Entry& b) { return a.used < b.used; });
    for (const Entry& m : models) {
        if (total <= budget_bytes_) break;
        if (m.path == fs::path(kept)) continue;
        if (fs::remove(m.path, ec)) total -= m.bytes;
    }
}

}  // namespace analogies
