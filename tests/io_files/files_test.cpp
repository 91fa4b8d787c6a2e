// io/files: what an output path may name and what happens to it, and that
// only regular files are read (issue 15: a render replaced /dev/null once).
// Devices are made with mknod in a private folder, never the system's own.
#include <catch2/catch.hpp>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "io/files.hpp"
#include "support/cli_run.hpp"

namespace fs = std::filesystem;
using canopy::ErrorKind;
using canopy::io::read_file;
using canopy::io::write_file_atomic;
using canopy::test::slurp;

namespace {

// A fresh folder per test case, removed at the end.
struct Folder {
    fs::path dir;
    explicit Folder(const std::string& name) {
        dir = fs::temp_directory_path() / ("canopy-files-test-" + std::to_string(::getpid()) + "-" + name);
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    ~Folder() { fs::remove_all(dir); }
    std::string operator/(const std::string& f) const { return (dir / f).string(); }
    // Names in the folder, sorted.
    std::vector<std::string> names() const {
        std::vector<std::string> n;
        for (const auto& e : fs::directory_iterator(dir)) n.push_back(e.path().filename().string());
        std::sort(n.begin(), n.end());
        return n;
    }
};

void put(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

mode_t mode_of(const std::string& path) {
    struct stat st {};
    REQUIRE(::lstat(path.c_str(), &st) == 0);
    return st.st_mode;
}

// A character device like /dev/null (1,3) or /dev/full (1,7), or false where
// this user may not make one (not root).
bool make_device(const std::string& path, unsigned minor) {
    return ::mknod(path.c_str(), S_IFCHR | 0666, makedev(1, minor)) == 0;
}

} // namespace

TEST_CASE("a new file is created and a regular file replaced, keeping its mode", "[files]") {
    Folder d("regular");
    REQUIRE(write_file_atomic(d / "a.png", "one"));
    CHECK(slurp(d / "a.png") == "one");
    ::chmod((d / "a.png").c_str(), 0600);
    REQUIRE(write_file_atomic(d / "a.png", "two"));
    CHECK(slurp(d / "a.png") == "two");
    CHECK((mode_of(d / "a.png") & 07777) == 0600);
    CHECK(S_ISREG(mode_of(d / "a.png")));
    CHECK(d.names() == std::vector<std::string>{"a.png"}); // no temporary left
}

TEST_CASE("a read-only target is refused and keeps its bytes", "[files]") {
    Folder d("readonly");
    put(d / "a.png", "precious");
    ::chmod((d / "a.png").c_str(), 0444);
    auto s = write_file_atomic(d / "a.png", "new");
    REQUIRE(!s);
    CHECK(s.error().kind == ErrorKind::Io);
    CHECK(s.error().to_string() == d / "a.png" + ": is read-only; not replaced");
    CHECK(slurp(d / "a.png") == "precious");
    CHECK(d.names() == std::vector<std::string>{"a.png"});
}

TEST_CASE("a symbolic link is followed: its target is replaced, the link stays", "[files]") {
    Folder d("link");
    put(d / "real.png", "old");
    ::chmod((d / "real.png").c_str(), 0640);
    fs::create_symlink("real.png", d / "link.png");
    REQUIRE(write_file_atomic(d / "link.png", "new"));
    CHECK(S_ISLNK(mode_of(d / "link.png")));
    CHECK(fs::read_symlink(d / "link.png") == "real.png");
    CHECK(slurp(d / "real.png") == "new");
    CHECK((mode_of(d / "real.png") & 07777) == 0640);
    CHECK(d.names() == std::vector<std::string>{"link.png", "real.png"});

    fs::create_symlink("missing.png", d / "dangling.png");
    auto s = write_file_atomic(d / "dangling.png", "x");
    REQUIRE(!s);
    CHECK(s.error().to_string() ==
          d / "dangling.png" + ": is a symbolic link to nothing (No such file or directory); not written");
    CHECK(!fs::exists(d / "missing.png"));
}

TEST_CASE("the temporary file is exclusive, unpredictable and beside the target", "[files]") {
    Folder d("temporary");
    std::vector<std::string> seen;
    auto hook = [&](const std::string& t) {
        seen.push_back(t);
        CHECK(S_ISREG(mode_of(t))); // created by us, not through a link
    };
    REQUIRE(write_file_atomic(d / "a.png", "1", hook));
    REQUIRE(write_file_atomic(d / "a.png", "2", hook));
    REQUIRE(seen.size() == 2);
    CHECK(seen[0] != seen[1]);
    for (const auto& t : seen) {
        const std::string name = fs::path(t).filename().string();
        CHECK(fs::path(t).parent_path() == d.dir);
        // ".a.png." + 16 hex digits + ".tmp"
        REQUIRE(name.size() == 7 + 16 + 4);
        CHECK(name.rfind(".a.png.", 0) == 0);
        CHECK(name.find_first_not_of("0123456789abcdef", 7) == 7 + 16);
    }
    CHECK(d.names() == std::vector<std::string>{"a.png"});
}

TEST_CASE("a run killed by SIGTERM or SIGINT while writing removes its temporary file", "[files]") {
    for (int sig : {SIGTERM, SIGINT}) {
        Folder d("signal" + std::to_string(sig));
        put(d / "a.png", "precious");
        const std::string target = d / "a.png";
        pid_t pid = ::fork();
        REQUIRE(pid >= 0);
        if (pid == 0) {
            canopy::io::remove_temporaries_on_signals();
            // The signal arrives with the new bytes complete in the
            // temporary file, just before the rename.
            (void)write_file_atomic(target, "new", [sig](const std::string&) { ::raise(sig); });
            ::_exit(0);
        }
        int status = 0;
        REQUIRE(::waitpid(pid, &status, 0) == pid);
        CHECK(WIFSIGNALED(status));
        CHECK(WTERMSIG(status) == sig);
        CHECK(d.names() == std::vector<std::string>{"a.png"});
        CHECK(slurp(target) == "precious");
    }
}

TEST_CASE("a character device is written in place, never replaced", "[files]") {
    Folder d("device");
    if (!make_device(d / "null", 3) || !make_device(d / "full", 7)) {
        WARN("not root: cannot make device nodes, skipped");
        return;
    }
    REQUIRE(write_file_atomic(d / "null", std::string(100000, 'x')));
    CHECK(S_ISCHR(mode_of(d / "null")));
    auto s = write_file_atomic(d / "full", "x");
    REQUIRE(!s);
    CHECK(s.error().kind == ErrorKind::Io);
    CHECK(s.error().to_string() == d / "full" + ": write failed: no space left on the device");
    CHECK(S_ISCHR(mode_of(d / "full")));
    // Through a link too: the device is written, the link stays.
    fs::create_symlink("null", d / "link");
    REQUIRE(write_file_atomic(d / "link", "x"));
    CHECK(S_ISLNK(mode_of(d / "link")));
    CHECK(S_ISCHR(mode_of(d / "null")));
    CHECK(d.names() == std::vector<std::string>{"full", "link", "null"});
}

TEST_CASE("a FIFO is written in place, as a shell's > would", "[files]") {
    Folder d("fifo");
    REQUIRE(::mkfifo((d / "pipe").c_str(), 0600) == 0);
    std::string got;
    std::thread reader([&] { got = slurp(d / "pipe"); });
    REQUIRE(write_file_atomic(d / "pipe", "through the pipe"));
    reader.join();
    CHECK(got == "through the pipe");
    CHECK(S_ISFIFO(mode_of(d / "pipe")));
}

TEST_CASE("paths that name no file are refused with the reason", "[files]") {
    Folder d("refused");
    fs::create_directories(d / "sub");
    auto msg = [](const canopy::Status& s) { return s ? std::string("ok") : s.error().to_string(); };
    CHECK(msg(write_file_atomic("", "x")) == "the output file name is empty");
    CHECK(msg(write_file_atomic(d / "sub", "x")) == d / "sub" + ": is a folder, not a file");
    CHECK(msg(write_file_atomic(d / "sub/", "x")) == d / "sub/" + ": names a folder, not a file");
    CHECK(msg(write_file_atomic(d / "none/a.png", "x")) ==
          d / "none/a.png" + ": cannot create a file in " + d / "none" + ": No such file or directory");
}

TEST_CASE("only regular files are read: FIFOs, devices and folders are refused at once", "[files]") {
    Folder d("read");
    REQUIRE(::mkfifo((d / "pipe").c_str(), 0600) == 0);
    auto msg = [](const canopy::Result<std::string>& r) {
        return r ? std::string("ok") : r.error().to_string();
    };
    // No writer ever opens the FIFO: a reader that waited for one would hang here.
    CHECK(msg(read_file(d / "pipe", 100)) == d / "pipe" + ": is a FIFO, not a regular file");
    CHECK(msg(read_file(d.dir.string(), 100)) == d.dir.string() + ": is a folder, not a file");
    CHECK(msg(read_file("/dev/zero", 100)) == "/dev/zero: is a character device, not a regular file");
    CHECK(msg(read_file(d / "missing", 100)) == d / "missing" + ": cannot open: No such file or directory");
    put(d / "big", std::string(101, 'x'));
    auto big = read_file(d / "big", 100);
    REQUIRE(!big);
    CHECK(big.error().kind == ErrorKind::LimitExceeded);
    CHECK(msg(big) == d / "big" + ": file is 101 bytes, more than the 100 allowed");
    put(d / "ok", std::string(100, 'y'));
    REQUIRE(read_file(d / "ok", 100));
    CHECK(*read_file(d / "ok", 100) == std::string(100, 'y'));
}

TEST_CASE("canopy render -o: devices written in place, - is standard output", "[files][cli]") {
    using canopy::test::run_canopy;
    Folder d("cli");
    std::string err, out;
    REQUIRE(run_canopy("render --size 32x32 -o " + d / "a.png", &err) == 0);
    REQUIRE(run_canopy("render --size 32x32 -o -", &err, &out) == 0);
    CHECK(canopy::test::without_wrote(err).empty());
    CHECK(out == slurp(d / "a.png"));
    if (make_device(d / "null", 3) && make_device(d / "full", 7)) {
        CHECK(run_canopy("render --size 32x32 -o " + d / "null", &err) == 0);
        CHECK(S_ISCHR(mode_of(d / "null")));
        CHECK(run_canopy("render --size 32x32 -o " + d / "full", &err) == 5);
        CHECK(err == "canopy: " + d / "full" + ": write failed: no space left on the device\n");
        CHECK(S_ISCHR(mode_of(d / "full")));
    }
}

TEST_CASE("text files whose lines end in CR alone are named as such", "[files]") {
    Folder d("cr");
    put(d / "mac.obj", "v 0 0 0\rv 1 0 0\rv 0 1 0\rf 1 2 3\r");
    auto r = canopy::io::read_text_file(d / "mac.obj", 1000);
    REQUIRE(!r);
    CHECK(r.error().kind == ErrorKind::Unsupported);
    CHECK(r.error().to_string() ==
          d / "mac.obj" +
              ":1: lines end in CR alone (classic Mac OS); convert them to LF or CRLF, e.g. tr '\\r' '\\n'");
    // CRLF, LF, a lone CR at the very end, and UTF-16 (left to the parsers) are not.
    for (const std::string& text : {std::string("v 0 0 0\r\nv 1 0 0\r\n"), std::string("v 0 0 0\nv 1\r0 0\n"),
                                    std::string("v 0 0 0\r"), std::string("\0v\0\r\0\n", 7)}) {
        put(d / "ok.obj", text);
        CHECK(canopy::io::read_text_file(d / "ok.obj", 1000));
    }
}

TEST_CASE("every file the CLI reads refuses a FIFO at once", "[files][cli]") {
    using canopy::test::run_canopy;
    Folder d("cli-fifo");
    REQUIRE(::mkfifo((d / "p").c_str(), 0600) == 0);
    const std::string out = d / "never.png";
    std::string err;
    const std::string want = "canopy: " + d / "p" + ": is a FIFO, not a regular file\n";
    const std::string render = "render --size 8x8 -o " + out + " ";
    const std::string tree = std::string(CANOPY_TEST_DATA) + "/lsystems/abop/";
    for (const std::string& args : {render + "--lsystem " + d / "p", render + "--mesh " + d / "p",
                                    render + "--style regions --painting " + d / "p",
                                    render + "--style regions --regions-file " + d / "p",
                                    render + tree + "fig1.24a.l --view-file " + d / "p", "info " + d / "p",
                                    "lsystem " + d / "p" + " --stats"}) {
        INFO(args);
        CHECK(run_canopy(args, &err) == 5);
        CHECK(err == want);
    }
    CHECK(!fs::exists(out));
}
