// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "result.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>

class QProcess;

namespace loco {

// Encodes RGBA frames (top row first, as OffscreenRenderer::rgba() hands
// them out) into an animated GIF or an MP4 by piping them into Debian's
// `ffmpeg` as raw video; the format follows the file extension.
//
// ffmpeg writes a hidden temporary file next to the target, which replaces
// the target (one rename) only when ffmpeg succeeded: a failed or cancelled
// export leaves no file, or the old file untouched. The rename is done here
// rather than through QSaveFile because another process writes the bytes,
// and MP4 needs a seekable output for its index.
//
// GIF: one pass with split + palettegen + paletteuse, so the palette fits
// the whole clip; ffmpeg keeps every frame in memory until the end (about
// width * height * 4 bytes each). MP4: H.264 (libx264) in yuv420p, odd
// sizes padded by one pixel to even ones, index at the front (faststart);
// mpeg4 when this ffmpeg has no libx264.
//
// Uses QProcess's blocking calls only, so it runs in any thread, with or
// without an event loop; one encoder belongs to one thread.
class ClipEncoder final
{
public:
    enum class Format { Gif, Mp4 };

    // The ffmpeg on PATH; empty when there is none.
    static std::string ffmpegPath();
    // Whether clips can be exported at all (the GUI enables its action on it).
    static bool isAvailable();
    // From the extension (.gif, .mp4, any case); nullopt for anything else.
    static std::optional<Format> formatFor(const std::string &path);
    // The frame size in the file: MP4 rounds odd sizes up to even.
    static std::pair<int, int> outputSize(Format format, int width, int height);
    // The message every caller shows when ffmpeg is missing.
    static std::string missingFfmpegMessage();

    ClipEncoder();
    ~ClipEncoder(); // abort()s an unfinished clip

    ClipEncoder(const ClipEncoder &) = delete;
    ClipEncoder &operator=(const ClipEncoder &) = delete;
    ClipEncoder(ClipEncoder &&) = delete;
    ClipEncoder &operator=(ClipEncoder &&) = delete;

    // Starts ffmpeg for a clip of width x height (1..16384) frames at fps
    // (0 < fps <= 1000) written to `path`. Errors name `path`.
    Result<void> open(const std::string &path, int width, int height, double fps);
    // One frame of width * height * 4 bytes. After an error the clip is
    // aborted (temporary file removed).
    Result<void> addFrame(std::span<const std::uint8_t> rgba);
    // Ends the input, waits for ffmpeg and moves the file into place.
    // `stop` is polled while ffmpeg works (a GIF is encoded at the end);
    // returning true aborts. Needs at least one frame.
    Result<void> finish(const std::function<bool()> &stop = {});
    // Kills ffmpeg and removes the temporary file; the target is untouched.
    void abort();

    bool isOpen() const { return m_process != nullptr; }
    Format format() const { return m_format; }
    int frameCount() const { return m_frames; }
    // While open: where ffmpeg writes (for tests and messages).
    const std::string &temporaryPath() const { return m_temporary; }

private:
    Error error(const std::string &message) const;
    // The last few lines ffmpeg printed, for error messages.
    std::string stderrTail();
    void drainStderr();

    std::unique_ptr<QProcess> m_process;
    std::string m_path;
    std::string m_temporary;
    std::string m_stderr; // bounded: only the tail is kept
    Format m_format = Format::Gif;
    int m_width = 0;
    int m_height = 0;
    int m_frames = 0;
};

} // namespace loco
