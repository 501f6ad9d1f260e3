#include "core/image/tiff_errors.h"

#include <tiffio.h>

#include <algorithm>
#include <cstdarg>
#include <cstdio>

namespace cornrow::core {

namespace {

thread_local std::string firstError;

void collectError(const char* module, const char* format, va_list args)
{
    if (!firstError.empty())
        return;
    char text[512];
    std::vsnprintf(text, sizeof text, format, args);
    firstError = module ? std::string(module) + ": " + text : std::string(text);
}

void ignoreWarning(const char*, const char*, va_list) {}

}  // namespace

TiffErrorCapture::TiffErrorCapture()
{
    firstError.clear();
    savedError_ = reinterpret_cast<void*>(TIFFSetErrorHandler(collectError));
    savedWarning_ = reinterpret_cast<void*>(TIFFSetWarningHandler(ignoreWarning));
}

TiffErrorCapture::~TiffErrorCapture()
{
    TIFFSetErrorHandler(reinterpret_cast<TIFFErrorHandler>(savedError_));
    TIFFSetWarningHandler(reinterpret_cast<TIFFErrorHandler>(savedWarning_));
}

std::string TiffErrorCapture::message(const std::string& fallback) const
{
    return firstError.empty() ? fallback : firstError;
}

std::string TiffErrorCapture::reason(const std::filesystem::path& file, const std::string& fallback) const
{
    std::string text = message(fallback);
    const std::string prefix = file.string() + ": ";
    for (std::size_t at = text.find(prefix); at != std::string::npos; at = text.find(prefix, at))
        text.erase(at, prefix.size());
    std::replace_if(text.begin(), text.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
    while (!text.empty() && text.back() == ' ')
        text.pop_back();
    return text.empty() ? fallback : text;
}

}  // namespace cornrow::core
