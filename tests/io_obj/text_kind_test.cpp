// What the OBJ and MTL readers show of text they did not understand (a short,
// escaped prefix), and that a file which is not OBJ or MTL text is refused
// before any of it is quoted (docs/security.md).
#include <catch2/catch.hpp>

#include <string>

#include "core/text.hpp"
#include "io/mtl.hpp"
#include "io/obj.hpp"

using canopy::ErrorKind;
using canopy::quote_input;
using canopy::Result;
using canopy::io::MtlLibrary;
using canopy::io::ObjScene;
using canopy::io::parse_mtl;
using canopy::io::parse_obj;

TEST_CASE("quote_input: at most 40 bytes, non-printables and backslashes as \\xNN", "[obj][security]") {
    CHECK(quote_input("Kq") == "Kq");
    CHECK(quote_input(std::string(40, 'a')) == std::string(40, 'a'));
    CHECK(quote_input(std::string(41, 'a')) == std::string(40, 'a') + "...");
    CHECK(quote_input("a\x1b[31mb\\c\x7f\xc3\xa9") == "a\\x1b[31mb\\x5cc\\x7f\\xc3\\xa9");
    CHECK(quote_input(std::string("a\0b", 3)) == "a\\x00b");
    CHECK(quote_input("abcdef", 3) == "abc...");
}

TEST_CASE("obj: an unknown statement is quoted short and escaped", "[obj][security]") {
    // 30 two-byte characters: 60 bytes, of which 40 are shown.
    std::string key;
    for (int i = 0; i < 30; ++i) key += "\xc3\xa9";
    Result<ObjScene> r = parse_obj("v 0 0 0\n" + key + " x\n", "t.obj", {});
    REQUIRE(r);
    REQUIRE(r->warnings.size() == 1);
    std::string shown;
    for (int i = 0; i < 20; ++i) shown += "\\xc3\\xa9";
    CHECK(r->warnings[0].to_string() == "t.obj:2: unsupported statement '" + shown + "...' skipped");
    // A long malformed token in an error: the same prefix.
    auto e = parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 " + std::string(100, 'z') + "\n", "t.obj", {});
    REQUIRE(!e);
    CHECK(e.error().to_string() == "t.obj:4: malformed vertex index '" + std::string(40, 'z') + "...'");
}

TEST_CASE("obj: a file that is not OBJ text is refused before it is quoted", "[obj][security]") {
    // A password file: its first statement is no OBJ statement.
    auto r = parse_obj("root:$6$s3cr3t:19000:0:99999:7:::\ndaemon:*:19000:0:99999:7:::\n", "t.obj", {});
    REQUIRE(!r);
    CHECK(r.error().kind == ErrorKind::InvalidInput);
    CHECK(r.error().to_string() == "t.obj:1: not an OBJ file: its first statement is not one OBJ has");
    // Comments and blank lines before the first statement are fine.
    CHECK(parse_obj("# exported\n\nv 0 0 0\n", "t.obj", {}));
    CHECK(parse_obj("", "t.obj", {}));
    // Binary: a NUL or another control byte anywhere, named by its line.
    auto nul = parse_obj(std::string("v 0 0 0\nv 1 0 0\n\0\0\x01", 19), "t.obj", {});
    REQUIRE(!nul);
    CHECK(nul.error().to_string() == "t.obj:3: NUL byte in a text line (binary file?)");
    auto ctl = parse_obj("v 0 0 0 \x1b[2J\n", "t.obj", {});
    REQUIRE(!ctl);
    CHECK(ctl.error().to_string() == "t.obj:1: control byte 0x1b in a text line (binary file?)");
    // Tabs, CR line ends, form feeds are text.
    CHECK(parse_obj("v\t0 0 0\r\n\fv 1 0 0\r\n", "t.obj", {}));
}

TEST_CASE("mtl: a file that is not MTL text is refused, an unknown statement quoted short",
          "[obj][security]") {
    auto r = parse_mtl("root:x:0:0:root:/root:/bin/bash\n", "m.mtl");
    REQUIRE(!r);
    CHECK(r.error().to_string() == "m.mtl:1: not an MTL file: its first statement is not one MTL has");
    auto b = parse_mtl(std::string("newmtl a\n\0", 10), "m.mtl");
    REQUIRE(!b);
    CHECK(b.error().to_string() == "m.mtl:2: NUL byte in a text line (binary file?)");
    // Statements Canopy skips still make it an MTL file; the first one may be any of them.
    Result<MtlLibrary> ok = parse_mtl("illum 2\nnewmtl a\n" + std::string(60, 'Q') + " 1\n", "m.mtl");
    REQUIRE(ok);
    REQUIRE(ok->warnings.size() == 1);
    CHECK(ok->warnings[0].to_string() ==
          "m.mtl:3: unknown statement '" + std::string(40, 'Q') + "...' skipped");
    auto bad = parse_mtl("newmtl a\nKd 1 2 " + std::string(50, '9') + "x\n", "m.mtl");
    REQUIRE(!bad);
    CHECK(bad.error().to_string() ==
          "m.mtl:2: Kd: expected 1 or 3 numbers, got '1 2 " + std::string(36, '9') + "...'");
}

TEST_CASE("obj: a material library the reader refuses stops the read at the mtllib line", "[obj][security]") {
    canopy::io::MtlReader refuse = [](const std::string& name) -> Result<std::string> {
        return canopy::make_error(ErrorKind::InvalidInput,
                                  "mtllib '" + name + "' is outside the mesh's folder");
    };
    auto r = parse_obj("v 0 0 0\nmtllib /etc/shadow\n", "t.obj", refuse);
    REQUIRE(!r);
    CHECK(r.error().kind == ErrorKind::InvalidInput);
    CHECK(r.error().to_string() == "t.obj:2: mtllib '/etc/shadow' is outside the mesh's folder");
    // One that cannot be read (Io) is still only a warning.
    canopy::io::MtlReader missing = [](const std::string& name) -> Result<std::string> {
        return canopy::make_error(ErrorKind::Io, "cannot read: No such file or directory", name);
    };
    auto w = parse_obj("v 0 0 0\nmtllib a.mtl\n", "t.obj", missing);
    REQUIRE(w);
    CHECK(w->warnings.size() == 1);
}
