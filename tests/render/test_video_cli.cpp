// `bubbledem render --video`: an MP4 that plays (ffprobe decodes every frame: count, size,
// codec), and without ffmpeg, or when it fails, a clear error and nothing written.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "render/render_fixture.hpp"

using Catch::Matchers::Contains;
using namespace render_test;

namespace {

// stdout of a shell command (stderr dropped); empty when it fails.
std::string output_of(const std::string& command) {
  std::string out;
  FILE* pipe = popen((command + " 2>/dev/null").c_str(), "r");
  std::array<char, 4096> buf;
  while (size_t n = fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
  return WEXITSTATUS(pclose(pipe)) == 0 ? out : "";
}

// ffprobe's decoded view of the first video stream and the container's duration.
nlohmann::json probe(const fs::path& mp4) {
  const std::string text = output_of(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,width,height,codec_name,pix_fmt:format=duration -of json " +
      mp4.string());
  REQUIRE_FALSE(text.empty());
  return nlohmann::json::parse(text);
}

const char* kClip = " --fps 100 --t-start-ms 60 --t-end-ms 150 --video-fps 10";  // 10 frames

}  // namespace

TEST_CASE("render --video writes an H.264 MP4 of every frame that ffprobe decodes", "[render][video]") {
  INFO("needs ffmpeg and ffprobe (Debian's ffmpeg; tools/setup.sh installs it)");
  REQUIRE_FALSE(output_of("ffprobe -version").empty());
  for (auto [w, h, even_w, even_h] : {std::array{320, 240, 320, 240}, std::array{161, 121, 162, 122}}) {
    const fs::path out = fresh_dir("video_" + std::to_string(w));
    const Cli r = run_cli("render " + captured_run().string() + " --out " + out.string() +
                          " --video --width " + std::to_string(w) + " --height " +
                          std::to_string(h) + kClip);
    INFO(r.output);
    REQUIRE(r.code == 0);
    REQUIRE(fs::exists(out / "frame_0009.png"));
    CHECK_FALSE(fs::exists(out / "frame_0010.png"));
    const nlohmann::json p = probe(out / "video.mp4");
    const nlohmann::json& s = p.at("streams").at(0);
    CHECK(s.at("codec_name") == "h264");
    CHECK(s.at("pix_fmt") == "yuv420p");
    CHECK(s.at("width") == even_w);  // odd sizes padded to even (yuv420p)
    CHECK(s.at("height") == even_h);
    CHECK(s.at("nb_read_frames") == "10");
    CHECK(std::stod(p.at("format").at("duration").get<std::string>()) == Approx(1.0).margin(0.05));
    fs::remove_all(out);
  }
}

// `bubbledem render ... --video` of the captured run with PATH=bin_dir only; code and output.
Cli render_with_path(const fs::path& bin_dir, const fs::path& out) {
  return cli_test::run_shell("PATH=" + bin_dir.string() + " " + BUBBLEDEM_BINARY + " render " +
                             captured_run().string() + " --out " + out.string() + " --video" +
                             kClip + " 2>&1");
}

// Nothing but bin/ in the parent: no output directory, no staging directory left.
void expect_nothing_written(const fs::path& parent) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(parent)) names.push_back(e.path().filename().string());
  CHECK(names == std::vector<std::string>{"bin"});
}

TEST_CASE("render --video without ffmpeg on PATH: a clear error, nothing written", "[render][video]") {
  captured_run();  // made with the full PATH
  const fs::path parent = fresh_dir("video_no_ffmpeg");
  fs::create_directories(parent / "bin");  // a PATH without ffmpeg
  const Cli r = render_with_path(parent / "bin", parent / "out");
  INFO(r.output);
  CHECK(r.code == 2);
  CHECK_THAT(r.output, Contains("--video needs the ffmpeg program, which is not installed"));
  CHECK_THAT(r.output, Contains("apt-get install ffmpeg"));
  expect_nothing_written(parent);
  fs::remove_all(parent);
}

TEST_CASE("render --video when ffmpeg fails midway: the error, no partial file", "[render][video]") {
  captured_run();
  const fs::path parent = fresh_dir("video_ffmpeg_fails");
  fs::create_directories(parent / "bin");
  const fs::path fake = parent / "bin" / "ffmpeg";  // answers -version, then writes half a file
  std::ofstream(fake) << "#!/bin/sh\n[ \"$1\" = -version ] && exit 0\n"
                         "for last; do :; done\necho partial > \"$last\"\nexit 1\n";
  fs::permissions(fake, fs::perms::owner_all);
  const Cli r = render_with_path(parent / "bin", parent / "out");
  INFO(r.output);
  CHECK(r.code == 2);
  CHECK_THAT(r.output, Contains("ffmpeg failed (exit 1) encoding"));
  CHECK_THAT(r.output, Contains("BUBBLEDEM_FFMPEG_VERBOSE=1"));
  expect_nothing_written(parent);
  fs::remove_all(parent);
}
