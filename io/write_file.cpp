// io/write_file: every output file is written here (see files.hpp for the
// promises). The interesting part is what the path names before anything is
// written: a regular file is replaced atomically, a device is written in
// place, anything else is refused.
#include <atomic>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include "io/files.hpp"

namespace canopy::io {
namespace {

Error io_error(const std::string& path, const std::string& what) {
    return make_error(ErrorKind::Io, what, path);
}

std::string errno_text(int e) {
    return std::strerror(e);
}

// Temporary files of writes in progress, for the signal handler. This is
// the one piece of process-wide state in io/: a signal handler can reach
// nothing else. Fixed slots with fixed buffers, so the handler only reads
// memory and calls unlink (async-signal-safe).
constexpr int kSlots = 16;
enum : int { kFree, kFilling, kInUse };
struct Slot {
    std::atomic<int> state{kFree};
    char path[PATH_MAX] = {};
};
Slot g_slots[kSlots];
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs lock-free atomics");

int claim_slot(const std::string& tmp) {
    if (tmp.size() >= PATH_MAX) return -1;
    for (int i = 0; i < kSlots; ++i) {
        int expected = kFree;
        if (!g_slots[i].state.compare_exchange_strong(expected, kFilling)) continue;
        // The handler reads the path only once the slot is kInUse.
        std::memcpy(g_slots[i].path, tmp.c_str(), tmp.size() + 1);
        g_slots[i].state.store(kInUse);
        return i;
    }
    return -1; // more than kSlots writes at once: no clean-up for this one
}

void release_slot(int i) {
    if (i >= 0) g_slots[i].state.store(kFree);
}

extern "C" void remove_and_reraise(int sig) {
    for (Slot& s : g_slots)
        if (s.state.load() == kInUse) ::unlink(s.path);
    ::signal(sig, SIG_DFL);
    ::raise(sig);
}

struct Fd {
    int fd = -1;
    ~Fd() {
        if (fd >= 0) ::close(fd);
    }
};

// Writes all of `bytes` to `fd`; errno of the failure, or 0.
int write_all(int fd, const std::string& bytes) {
    size_t done = 0;
    while (done < bytes.size()) {
        ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return errno;
        if (n == 0) return EIO;
        done += size_t(n);
    }
    return 0;
}

std::string write_failure(int e) {
    if (e == ENOSPC) return "write failed: no space left on the device";
    return "write failed: " + errno_text(e);
}

// In place: a character device or a FIFO, opened as a shell's `>` opens it.
Status write_in_place(const std::string& path, const std::string& bytes) {
    Fd f{::open(path.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY)};
    if (f.fd < 0) return io_error(path, "cannot open for writing: " + errno_text(errno));
    struct stat st {};
    if (::fstat(f.fd, &st) != 0 || !(S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)))
        return io_error(path, "changed while it was opened; not written");
    if (int e = write_all(f.fd, bytes)) return io_error(path, write_failure(e));
    return {};
}

// "/a/b/c.png" -> {"/a/b", "c.png"}; "c.png" -> {".", "c.png"}.
std::pair<std::string, std::string> split(const std::string& path) {
    size_t slash = path.find_last_of('/');
    if (slash == std::string::npos) return {".", path};
    if (slash == 0) return {"/", path.substr(1)};
    return {path.substr(0, slash), path.substr(slash + 1)};
}

// A name nobody can guess, so nothing can be planted there beforehand
// (and O_EXCL refuses anything that is).
std::string random_suffix() {
    unsigned char r[8] = {};
    ssize_t n = ::getrandom(r, sizeof r, GRND_NONBLOCK);
    if (n != ssize_t(sizeof r)) {
        // No entropy yet (early boot): the address of a stack object and
        // the time still make a clash unlikely; O_EXCL makes it harmless.
        uint64_t x = uint64_t(uintptr_t(&r)) ^ uint64_t(::time(nullptr)) * 0x9E3779B97F4A7C15ull ^
                     uint64_t(::getpid()) << 32;
        std::memcpy(r, &x, sizeof r);
    }
    static const char hex[] = "0123456789abcdef";
    std::string s;
    for (unsigned char c : r) {
        s += hex[c >> 4];
        s += hex[c & 15];
    }
    return s;
}

// Replaces the regular file (or creates the file) at `target`, which is a
// path with no symbolic link as its last part. `existing` is its stat, or
// nullptr when it does not exist yet.
Status replace_regular(const std::string& shown, const std::string& target, const std::string& bytes,
                       const struct stat* existing, const BeforeRename& hook) {
    if (existing) {
        // rename() needs only the folder's permission, so a read-only file
        // would be replaced without a word; refuse it as `>` would.
        const bool no_write_bits = (existing->st_mode & (S_IWUSR | S_IWGRP | S_IWOTH)) == 0;
        if (no_write_bits || ::access(target.c_str(), W_OK) != 0)
            return io_error(shown, "is read-only; not replaced");
    }
    const auto [folder, name] = split(target);
    std::string tmp;
    Fd f;
    for (int attempt = 0; attempt < 16 && f.fd < 0; ++attempt) {
        tmp = (folder == "/" ? std::string("/") : folder + "/") + "." + name + "." + random_suffix() + ".tmp";
        f.fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
        if (f.fd < 0 && errno != EEXIST)
            return io_error(shown, "cannot create a file in " + folder + ": " + errno_text(errno));
    }
    if (f.fd < 0) return io_error(shown, "cannot create a temporary file in " + folder);
    const int slot = claim_slot(tmp);
    auto fail = [&](const std::string& what) {
        ::unlink(tmp.c_str());
        release_slot(slot);
        return io_error(shown, what);
    };
    if (existing) {
        // The replacement keeps the mode (0600 stays 0600) and, where we may
        // (root), the owner.
        if (::fchmod(f.fd, existing->st_mode & 07777) != 0)
            return fail("cannot keep the file's mode: " + errno_text(errno));
        if (::geteuid() == 0 && ::fchown(f.fd, existing->st_uid, existing->st_gid) != 0)
            return fail("cannot keep the file's owner: " + errno_text(errno));
    }
    if (int e = write_all(f.fd, bytes)) return fail(write_failure(e));
    if (::close(f.fd) != 0) {
        f.fd = -1;
        return fail(write_failure(errno));
    }
    f.fd = -1;
    if (hook) hook(tmp);
    if (::rename(tmp.c_str(), target.c_str()) != 0) return fail("cannot replace: " + errno_text(errno));
    release_slot(slot);
    return {};
}

} // namespace

void remove_temporaries_on_signals() {
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
        struct sigaction sa {};
        sa.sa_handler = remove_and_reraise;
        sigemptyset(&sa.sa_mask);
        sa.sa_flags = SA_RESETHAND;
        ::sigaction(sig, &sa, nullptr);
    }
}

Status write_file_atomic(const std::string& path, const std::string& bytes) {
    return write_file_atomic(path, bytes, nullptr);
}

Status write_file_atomic(const std::string& path, const std::string& bytes, const BeforeRename& hook) {
    if (path.empty()) return make_error(ErrorKind::Io, "the output file name is empty");
    if (path == "-") {
        if (int e = write_all(STDOUT_FILENO, bytes)) return io_error("standard output", write_failure(e));
        return {};
    }
    if (path.back() == '/') return io_error(path, "names a folder, not a file");
    struct stat link {};
    if (::lstat(path.c_str(), &link) != 0) {
        if (errno != ENOENT) return io_error(path, "cannot write: " + errno_text(errno));
        return replace_regular(path, path, bytes, nullptr, hook);
    }
    std::string target = path;
    struct stat st = link;
    if (S_ISLNK(link.st_mode)) {
        if (::stat(path.c_str(), &st) != 0)
            return io_error(path, "is a symbolic link to nothing (" + errno_text(errno) + "); not written");
        if (S_ISREG(st.st_mode)) {
            // Replace the file the link points to, not the link.
            char* real = ::realpath(path.c_str(), nullptr);
            if (!real) return io_error(path, "cannot follow the symbolic link: " + errno_text(errno));
            target = real;
            std::free(real);
        }
    }
    if (S_ISREG(st.st_mode)) return replace_regular(path, target, bytes, &st, hook);
    if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) return write_in_place(path, bytes);
    if (S_ISDIR(st.st_mode)) return io_error(path, "is a folder, not a file");
    if (S_ISBLK(st.st_mode))
        return io_error(path, "is a block device; Canopy does not write images onto disks");
    return io_error(path, "is a socket or other special file; not written");
}

} // namespace canopy::io
