#pragma once
// MP4 from a numbered PNG sequence, through the ffmpeg program when it is installed.
#include <string>

namespace bubbledem::render {

bool ffmpeg_available();
// Encodes DIR/frame_%04d.png at `fps` frames per second of video into `mp4_path` (H.264,
// yuv420p). Throws InputError if ffmpeg is not installed or fails.
void encode_video(const std::string& frames_dir, double fps, const std::string& mp4_path);

}  // namespace bubbledem::render
