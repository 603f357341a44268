// The pure parts of qmap-video: the style catalogue, output names, the output size and
// the scene text of one frame (no I/O).
#pragma once

#include <string>
#include <vector>

namespace qvid {

// Every identifier declared as `#declare QMap_F_<Name> =` in the text of qmap_styles.inc,
// in the order of the file, without duplicates.
std::vector<std::string> parse_style_names(const std::string& styles_inc_text);

// "frame_0001.png" for frame 1 of a clip of `count` frames: at least 4 digits, more when
// count needs them.
std::string frame_file_name(int frame, int count);

// The output size: W x H as asked, a 0 replaced to keep the source's aspect ratio, both 0
// meaning the source's size. Results are at least 1.
void resolve_size(int asked_w, int asked_h, int source_w, int source_h, int& w, int& h);

// A POV-Ray string literal for `text` (quotes and backslashes escaped).
std::string pov_string(const std::string& text);

// The scene of the whole clip, rendered once as a POV-Ray animation (+KFI1 +KFF<count>;
// a single frame without them): frame f reads in_<f, 6 digits>.png (the name
// input_frame_name gives) and calls QMap_Image_Frame with Frame = f (1 for a still).
std::string clip_scene(const std::string& style, double time_scale, double mark_scale);

// "in_000003.png": the converted input of frame 3, as the scene of clip_scene reads it.
std::string input_frame_name(int frame);

// The file POV-Ray writes for frame `frame` of `count` with +Orender_.png: "render_.png"
// for a still (count 1), else the frame number padded to the digits of count.
std::string pov_render_name(int frame, int count);

// True for file names whose extension is a video clip's (mp4, mov, mkv, avi, webm, ...).
bool is_clip_name(const std::string& path);

}  // namespace qvid
