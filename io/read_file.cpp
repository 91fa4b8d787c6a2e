// io/read_file: every input file is read here (see files.hpp).
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "io/files.hpp"

namespace canopy::io {
namespace {

const char* kind_of(mode_t m) {
    if (S_ISDIR(m)) return "a folder";
    if (S_ISFIFO(m)) return "a FIFO";
    if (S_ISCHR(m)) return "a character device";
    if (S_ISBLK(m)) return "a block device";
    if (S_ISSOCK(m)) return "a socket";
    return "not a regular file";
}

struct Fd {
    int fd = -1;
    ~Fd() {
        if (fd >= 0) ::close(fd);
    }
};

} // namespace

// "-": standard input, read to its end (a pipe or a redirected file), at
// most max_bytes. Blocking is right here: the user asked for it.
static Result<std::string> read_standard_input(size_t max_bytes) {
    std::string data;
    char buf[65536];
    for (;;) {
        ssize_t n = ::read(0, buf, sizeof buf);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0)
            return make_error(ErrorKind::Io, std::string("read failed: ") + std::strerror(errno),
                              "standard input");
        if (n == 0) break;
        if (data.size() + size_t(n) > max_bytes)
            return make_error(ErrorKind::LimitExceeded,
                              "more than the " + std::to_string(max_bytes) + " bytes allowed",
                              "standard input");
        data.append(buf, size_t(n));
    }
    return data;
}

Result<std::string> read_file(const std::string& path, size_t max_bytes) {
    if (path.empty()) return make_error(ErrorKind::Io, "the file name is empty");
    if (path == "-") return read_standard_input(max_bytes);
    // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a
    // writer; it has no effect on the regular files that are read.
    Fd f{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
    if (f.fd < 0) return make_error(ErrorKind::Io, std::string("cannot open: ") + std::strerror(errno), path);
    struct stat st {};
    if (::fstat(f.fd, &st) != 0)
        return make_error(ErrorKind::Io, std::string("cannot read: ") + std::strerror(errno), path);
    if (S_ISDIR(st.st_mode)) return make_error(ErrorKind::Io, "is a folder, not a file", path);
    if (!S_ISREG(st.st_mode))
        return make_error(ErrorKind::Io, std::string("is ") + kind_of(st.st_mode) + ", not a regular file",
                          path);
    const uint64_t size = uint64_t(st.st_size);
    if (size > max_bytes)
        return make_error(ErrorKind::LimitExceeded,
                          "file is " + std::to_string(size) + " bytes, more than the " +
                              std::to_string(max_bytes) + " allowed",
                          path);
    // The file may change while it is read: read what fstat promised and
    // refuse one that grew past the limit meanwhile.
    std::string data(size_t(size), '\0');
    size_t got = 0;
    while (got < data.size()) {
        ssize_t n = ::read(f.fd, data.data() + got, data.size() - got);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0)
            return make_error(ErrorKind::Io, std::string("read failed: ") + std::strerror(errno), path);
        if (n == 0) break;
        got += size_t(n);
    }
    data.resize(got);
    char probe;
    ssize_t more;
    while ((more = ::read(f.fd, &probe, 1)) < 0 && errno == EINTR) {
    }
    if (more > 0) return make_error(ErrorKind::Io, "the file changed while it was read", path);
    return data;
}

Result<std::string> read_text_file(const std::string& path, size_t max_bytes) {
    auto text = read_file(path, max_bytes);
    if (!text) return text;
    // The first line end decides: a CR not followed by LF before any LF.
    // (UTF-16 puts a NUL after or before each CR: the parsers name that.)
    const size_t cr = text->find('\r'), lf = text->find('\n');
    if (cr != std::string::npos && cr + 1 < text->size() && cr < lf && (*text)[cr + 1] != '\n' &&
        (*text)[cr + 1] != '\0' && (cr == 0 || (*text)[cr - 1] != '\0'))
        return make_error(ErrorKind::Unsupported,
                          "lines end in CR alone (classic Mac OS); convert them to LF or CRLF, "
                          "e.g. tr '\\r' '\\n'",
                          path, 1);
    return text;
}

} // namespace canopy::io
