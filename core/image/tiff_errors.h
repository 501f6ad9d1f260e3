#pragma once
// libtiff reports problems through process-wide handlers that print to stderr. While one of these
// guards lives, libtiff's errors are collected instead (warnings are dropped), so the caller can
// throw one InputError line that names the file. Not reentrant across threads: TIFF I/O in
// cornrow happens on one thread.

#include <filesystem>
#include <string>

namespace cornrow::core {

class TiffErrorCapture {
public:
    TiffErrorCapture();
    ~TiffErrorCapture();
    TiffErrorCapture(const TiffErrorCapture&) = delete;
    TiffErrorCapture& operator=(const TiffErrorCapture&) = delete;

    // The first error libtiff reported since construction, or `fallback` if none.
    std::string message(const std::string& fallback) const;
    // The same, for a line that names `file` already: the file name dropped where libtiff repeats
    // it, newlines flattened.
    std::string reason(const std::filesystem::path& file, const std::string& fallback = "libtiff gave no reason") const;

private:
    // Restored on destruction, so captures nest (an inner one restores the outer's collector).
    void* savedError_;
    void* savedWarning_;
};

}  // namespace cornrow::core
