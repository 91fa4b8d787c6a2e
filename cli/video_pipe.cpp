#include "cli/video_pipe.hpp"

#include <cstdlib>
#include <filesystem>
#include <sys/wait.h>
#include <unistd.h>

#include "core/text.hpp"

namespace canopy::cli {
namespace {

std::string shell_quote(const std::string& s) {
    std::string out = "'";
    for (char c : s) {
        if (c == '\'')
            out += "'\\''";
        else
            out += c;
    }
    return out + "'";
}

Error io_error(const std::string& m, const std::string& file) {
    return make_error(ErrorKind::Io, m, file);
}

} // namespace

std::string find_on_path(const std::string& tool) {
    const char* path = std::getenv("PATH");
    if (!path) return {};
    std::string p(path);
    size_t start = 0;
    while (start <= p.size()) {
        size_t end = p.find(':', start);
        if (end == std::string::npos) end = p.size();
        const std::string full = (end > start ? p.substr(start, end - start) : std::string(".")) + "/" + tool;
        if (::access(full.c_str(), X_OK) == 0 && std::filesystem::is_regular_file(full)) return full;
        start = end + 1;
    }
    return {};
}

VideoPipe::~VideoPipe() {
    if (pipe_) {
        ::pclose(pipe_);
        std::error_code ec;
        std::filesystem::remove(partial_, ec);
    }
}

// ffmpeg's output options for the file's extension.
static Result<std::string> codec_for(const std::string& file) {
    const std::string lower = ascii_lower(file);
    auto ends = [&](const char* x) {
        const std::string s(x);
        return lower.size() > s.size() && lower.compare(lower.size() - s.size(), s.size(), s) == 0;
    };
    if (ends(".mp4"))
        return std::string(
            "-f mp4 -c:v libx264 -pix_fmt yuv420p -vf pad=ceil(iw/2)*2:ceil(ih/2)*2 -movflags +faststart");
    if (ends(".webm")) return std::string("-f webm -c:v libvpx-vp9 -pix_fmt yuv420p -b:v 0 -crf 32");
    if (ends(".gif")) return std::string("-f gif -vf split[a][b];[a]palettegen[p];[b][p]paletteuse");
    return make_error(ErrorKind::InvalidInput,
                      "--video: expected a .mp4, .webm or .gif file, got '" + quote_input(file, 256) + "'");
}

Status VideoPipe::check(const std::string& file) {
    if (auto c = codec_for(file); !c) return c.error();
    if (find_on_path("ffmpeg").empty())
        return make_error(
            ErrorKind::Unsupported,
            "--video: ffmpeg is not on PATH (Debian: apt-get install ffmpeg); no frames were drawn");
    return {};
}

Status VideoPipe::open(const std::string& file, int width, int height, double fps) {
    if (Status s = check(file); !s) return s;
    const std::string codec = *codec_for(file);
    const std::string ffmpeg = find_on_path("ffmpeg");
    std::error_code ec;
    const std::filesystem::path parent = std::filesystem::path(file).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent, ec);
    if (ec) return io_error("cannot create the folder: " + ec.message(), parent.string());
    file_ = file;
    partial_ = file + ".partial";
    width_ = width;
    height_ = height;
    char rate[32];
    std::snprintf(rate, sizeof rate, "%.6g", fps);
    const std::string cmd = shell_quote(ffmpeg) +
                            " -hide_banner -loglevel error -nostdin -y -f rawvideo -pix_fmt rgba -s " +
                            std::to_string(width) + "x" + std::to_string(height) + " -r " + rate + " -i - " +
                            codec + " " + shell_quote(partial_);
    pipe_ = ::popen(cmd.c_str(), "w");
    if (!pipe_) return io_error("--video: cannot start ffmpeg", file);
    return {};
}

Status VideoPipe::write(const raster::ImageRGBA8& f) {
    if (!pipe_) return make_error(ErrorKind::Internal, "video pipe not open");
    if (f.width != width_ || f.height != height_)
        return make_error(ErrorKind::Internal, "video frame of another size");
    if (std::fwrite(f.pixels.data(), 1, f.pixels.size(), pipe_) != f.pixels.size())
        return io_error("--video: ffmpeg stopped taking frames", file_);
    return {};
}

Status VideoPipe::finish() {
    if (!pipe_) return {};
    const int status = ::pclose(pipe_);
    pipe_ = nullptr;
    std::error_code ec;
    if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0)) {
        std::filesystem::remove(partial_, ec);
        return io_error("--video: ffmpeg failed (exit " +
                            std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")",
                        file_);
    }
    std::filesystem::rename(partial_, file_, ec);
    if (ec) return io_error("cannot rename the movie into place: " + ec.message(), file_);
    return {};
}

} // namespace canopy::cli
