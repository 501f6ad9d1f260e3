#include "datasets/label_table_loader.h"

#include "core/error.h"
#include "core/json_text.h"
#include "core/text_file.h"
#include "datasets/message_text.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string_view>
#include <system_error>

namespace cornrow::datasets {

namespace {

namespace fs = std::filesystem;

constexpr std::size_t kLutEntries = 256;
constexpr std::size_t kMricronLutBytes = 3 * kLutEntries;

// What one file gives: its labels in file order (id 0 included), and whether with colours (an
// MRIcron .txt names its labels only).
struct Parsed {
    std::vector<core::Label> labels;
    bool coloured = true;
};

std::string lowerExtension(const fs::path& path)
{
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

std::string defaultName(int id) { return "label " + std::to_string(id); }

// The first control byte that no text has, or npos. Every binary MRIcron table installed with
// mricron has dozens (ramps pass through 0 to 31), so a .lut without one is text.
std::size_t firstBinaryByte(std::string_view bytes)
{
    const auto it = std::find_if(bytes.begin(), bytes.end(), [](char c) {
        const auto u = static_cast<unsigned char>(c);
        return (u < 0x20 && u != '\t' && u != '\n' && u != '\r' && u != '\v' && u != '\f') || u == 0x7f;
    });
    return it == bytes.end() ? std::string_view::npos : static_cast<std::size_t>(it - bytes.begin());
}

Parsed parseMricronLut(std::string_view bytes, const std::string& name)
{
    if (bytes.size() != kMricronLutBytes)
        throw core::InputError(name + ": an MRIcron colour table is 768 bytes (256 red, then green, then blue), this one is " +
                               std::to_string(bytes.size()));
    Parsed parsed;
    for (std::size_t i = 0; i < kLutEntries; ++i) {
        const auto channel = [&](std::size_t c) { return static_cast<unsigned char>(bytes[c * kLutEntries + i]) / 255.0; };
        const int id = static_cast<int>(i);
        parsed.labels.push_back({id, defaultName(id), {channel(0), channel(1), channel(2)}, 1.0});
    }
    return parsed;
}

// ---- Text tables --------------------------------------------------------------------------------

enum class TextFormat { ItkSnap, Fsl, FreeSurfer, MricronNames };

std::string expectedLine(TextFormat format)
{
    switch (format) {
    case TextFormat::ItkSnap: return "expected IDX R G B A VIS MSH \"LABEL NAME\" (ITK-SNAP label descriptions)";
    case TextFormat::Fsl: return "expected \"index r g b name\", r g b 0 to 1 (FSL / FSLeyes LUT)";
    case TextFormat::FreeSurfer: return "expected \"index name r g b a\" (3D Slicer / FreeSurfer colour table)";
    case TextFormat::MricronNames: break;
    }
    return "expected \"index name [code]\" (MRIcron names)";
}

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

std::vector<std::string_view> wordsOf(std::string_view line)
{
    std::vector<std::string_view> words;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && isSpace(line[i]))
            ++i;
        std::size_t j = i;
        while (j < line.size() && !isSpace(line[j]))
            ++j;
        if (j > i)
            words.push_back(line.substr(i, j - i));
        i = j;
    }
    return words;
}

// The text from the start of `first` to the end of `last`, words of one line, as written: a name's
// inner spaces are kept.
std::string span(std::string_view first, std::string_view last)
{
    return {first.data(), static_cast<std::size_t>(last.data() + last.size() - first.data())};
}

// A number as tables write them (sign, digits, point, exponent), in range or not; not "nan" or
// "inf", which are names.
bool isNumber(std::string_view word)
{
    if (word.empty() || !(std::isdigit(static_cast<unsigned char>(word[0])) || word[0] == '-' || word[0] == '.'))
        return false;
    double value = 0.0;
    const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
    return end == word.data() + word.size() && (ec == std::errc{} || ec == std::errc::result_out_of_range);
}

std::optional<long long> wholeNumber(std::string_view word)
{
    long long value = 0;
    const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (ec != std::errc{} || end != word.data() + word.size())
        return std::nullopt;
    return value;
}

// One line of a text table, and the refusals that name it.
class TextLine {
public:
    TextLine(const std::string& file, int number, std::string_view text, TextFormat format)
        : file_(file), number_(number), text_(text), format_(format)
    {
    }

    [[noreturn]] void fail(const std::string& what) const
    {
        throw core::InputError(file_ + ": line " + std::to_string(number_) + ": " + what);
    }
    [[noreturn]] void misfit() const { fail(expectedLine(format_)); }

    int id(std::string_view word) const
    {
        if (!isNumber(word))
            misfit();
        long long value = 0;
        const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
        const bool whole = end == word.data() + word.size();
        if (whole && (ec == std::errc::result_out_of_range || (ec == std::errc{} && (value < 0 || value > core::kMaxLabelId))))
            fail("label id " + printable(word) + " is outside 0 to " + std::to_string(core::kMaxLabelId));
        if (!whole || ec != std::errc{})
            fail("label id " + printable(word) + " is not a whole number");
        return static_cast<int>(value);
    }

    // A colour component or alpha written 0 to 255, as a fraction.
    double byteValue(std::string_view word, const char* what) const
    {
        if (!isNumber(word))
            misfit();
        const auto value = wholeNumber(word);
        if (!value)
            fail(std::string(what) + " " + printable(word) + " is not a whole number 0 to 255");
        if (*value < 0 || *value > 255)
            fail(std::string(what) + " " + printable(word) + " is outside 0 to 255");
        return static_cast<double>(*value) / 255.0;
    }

    double unitValue(std::string_view word, const char* what) const
    {
        if (!isNumber(word))
            misfit();
        double value = 0.0;
        const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
        if (ec != std::errc{} || !std::isfinite(value) || value < 0.0 || value > 1.0)
            fail(std::string(what) + " " + printable(word) + " is outside 0 to 1");
        return value;
    }

    // IDX R G B A VIS MSH "LABEL NAME": ITK-SNAP's SaveLabelDescriptions writes the name last, in
    // quotes, unescaped (a quote inside a name ends nothing: the last quote closes it).
    core::Label itkSnap() const
    {
        const std::size_t open = text_.find('"'), close = text_.rfind('"');
        if (open == std::string_view::npos || close == open)
            misfit();
        if (!std::all_of(text_.begin() + static_cast<std::ptrdiff_t>(close) + 1, text_.end(), isSpace))
            misfit();
        const auto w = wordsOf(text_.substr(0, open));
        if (w.size() != 7 || !wholeNumber(w[5]) || !wholeNumber(w[6]))
            misfit();
        // VIS (shown by default) and MSH (meshed) are the viewer's business there, not a colour:
        // a hidden label keeps its opacity A.
        return {id(w[0]), std::string(text_.substr(open + 1, close - open - 1)),
                {byteValue(w[1], "red"), byteValue(w[2], "green"), byteValue(w[3], "blue")}, unitValue(w[4], "opacity")};
    }

    core::Label fsl() const
    {
        const auto w = wordsOf(text_);
        if (w.size() < 5)
            misfit();
        return {id(w[0]), span(w[4], w.back()),
                {unitValue(w[1], "red"), unitValue(w[2], "green"), unitValue(w[3], "blue")}, 1.0};
    }

    // The opacity is the alpha column as written, a / 255 (resolved for the whole file later).
    core::Label freeSurfer() const
    {
        const auto w = wordsOf(text_);
        const std::size_t n = w.size();
        if (n < 6)
            misfit();
        return {id(w[0]), span(w[1], w[n - 5]),
                {byteValue(w[n - 4], "red"), byteValue(w[n - 3], "green"), byteValue(w[n - 2], "blue")},
                byteValue(w[n - 1], "alpha")};
    }

    core::Label mricronNames() const
    {
        const auto w = wordsOf(text_);
        std::size_t n = w.size();
        if (n < 2)
            misfit();
        if (n >= 3 && wholeNumber(w.back()))
            --n;  // aal.nii.txt's third column, a code of the atlas's own
        return {id(w[0]), span(w[1], w[n - 1]), glm::dvec3(1.0), 1.0};
    }

private:
    const std::string& file_;
    int number_;
    std::string_view text_;
    TextFormat format_;
};

// The format of a table by its first label line.
TextFormat recognise(const std::string& file, int number, std::string_view line)
{
    const auto w = wordsOf(line);
    const std::size_t n = w.size();
    if (line.find('"') != std::string_view::npos)
        return TextFormat::ItkSnap;
    if (isNumber(w[0]) && n >= 5 && isNumber(w[1]) && isNumber(w[2]) && isNumber(w[3]))
        return TextFormat::Fsl;
    if (isNumber(w[0]) && n >= 6 && !isNumber(w[1]) && isNumber(w[n - 4]) && isNumber(w[n - 3]) && isNumber(w[n - 2]) &&
        isNumber(w[n - 1]))
        return TextFormat::FreeSurfer;
    if (isNumber(w[0]) && n >= 2 && !isNumber(w[1]))
        return TextFormat::MricronNames;
    throw core::InputError(file + ": line " + std::to_string(number) +
                           ": not a colour table's line: expected \"index name r g b a\" (3D Slicer / FreeSurfer), "
                           "\"index r g b name\" (FSL), IDX R G B A VIS MSH \"LABEL NAME\" (ITK-SNAP) or \"index name\" "
                           "(MRIcron names)");
}

Parsed parseText(std::string_view text, const std::string& file)
{
    Parsed parsed;
    std::optional<TextFormat> format;
    std::vector<int> firstLine(core::kMaxLabelId + 1, 0);
    int number = 0;
    for (std::size_t start = 0; start < text.size();) {
        const std::size_t end = std::min(text.find('\n', start), text.size());
        const std::string_view line = text.substr(start, end - start);
        start = end + 1;
        ++number;
        const auto first = std::find_if_not(line.begin(), line.end(), isSpace);
        if (first == line.end() || *first == '#')
            continue;
        if (!format)
            format = recognise(file, number, line);
        const TextLine reader(file, number, line, *format);
        core::Label label;
        switch (*format) {
        case TextFormat::ItkSnap: label = reader.itkSnap(); break;
        case TextFormat::Fsl: label = reader.fsl(); break;
        case TextFormat::FreeSurfer: label = reader.freeSurfer(); break;
        case TextFormat::MricronNames: label = reader.mricronNames(); break;
        }
        int& seen = firstLine[static_cast<std::size_t>(label.id)];
        if (seen)
            reader.fail("label id " + std::to_string(label.id) + " is given twice (first on line " + std::to_string(seen) + ")");
        seen = number;
        parsed.labels.push_back(std::move(label));
    }
    parsed.coloured = format != TextFormat::MricronNames;
    // The sixth column is alpha in 3D Slicer's .ctbl (255 opaque) but written 0 for every label of
    // FreeSurferColorLUT.txt, whose tools ignore it or read it as transparency. So a / 255, unless
    // every label (the background aside) has 0: then the file is FreeSurfer's and opaque.
    const auto clear = [](const core::Label& l) { return l.id == 0 || l.opacity == 0.0; };
    if (format == TextFormat::FreeSurfer && std::all_of(parsed.labels.begin(), parsed.labels.end(), clear))
        for (core::Label& l : parsed.labels)
            l.opacity = 1.0;
    return parsed;
}

// ---- JSON ---------------------------------------------------------------------------------------

Parsed parseJson(const std::string& text, const std::string& file)
{
    nlohmann::json json = core::parseJsonText(text, file);
    if (!json.is_object() || !json.contains("labels") || !(json["labels"].is_array() || json["labels"].is_object()))
        throw core::InputError(file + ": expected {\"labels\": [{\"id\": 1, \"name\": \"...\", \"colour\": [r, g, b], "
                                      "\"opacity\": 1}, ...]} or {\"labels\": {\"1\": {\"name\": ...}, ...}}");
    Parsed parsed;
    std::vector<bool> seen(core::kMaxLabelId + 1, false);
    const auto idOf = [&](const nlohmann::json& value, const std::string& where) {
        // Unsigned first: a number above 2^63 read as signed would wrap.
        const bool inRange = value.is_number_unsigned()  ? value.get<std::uint64_t>() <= core::kMaxLabelId
                             : value.is_number_integer() ? value.get<std::int64_t>() >= 0 &&
                                                               value.get<std::int64_t>() <= core::kMaxLabelId
                                                         : false;
        if (!inRange)
            throw core::InputError(file + ": " + where + ": the id must be a whole number 0 to " +
                                   std::to_string(core::kMaxLabelId));
        return value.get<int>();
    };
    const auto entry = [&](const nlohmann::json& e, std::optional<int> key, const std::string& where) {
        if (!e.is_object())
            throw core::InputError(file + ": " + where +
                                   ": expected an object {\"id\": ..., \"name\": ..., \"colour\": [r, g, b]}");
        if (!key && !e.contains("id"))
            throw core::InputError(file + ": " + where + ": no \"id\"");
        const int id = e.contains("id") ? idOf(e["id"], where) : *key;
        if (key && id != *key)
            throw core::InputError(file + ": " + where + ": \"id\" " + std::to_string(id) + " is not its key");
        if (seen[static_cast<std::size_t>(id)])
            throw core::InputError(file + ": " + where + ": label id " + std::to_string(id) + " is given twice");
        seen[static_cast<std::size_t>(id)] = true;
        core::Label label{id, defaultName(id), glm::dvec3(1.0), 1.0};
        if (e.contains("name")) {
            if (!e["name"].is_string())
                throw core::InputError(file + ": " + where + ": \"name\" must be a string");
            label.name = e["name"].get<std::string>();
        }
        const char* colourKey = e.contains("colour") ? "colour" : "color";
        const auto& colour = e.contains(colourKey) ? e[colourKey] : nlohmann::json();
        const auto unit = [](const nlohmann::json& v) {
            return v.is_number() && std::isfinite(v.get<double>()) && v.get<double>() >= 0.0 && v.get<double>() <= 1.0;
        };
        if (!colour.is_array() || colour.size() != 3 || !std::all_of(colour.begin(), colour.end(), unit))
            throw core::InputError(file + ": " + where + ": \"colour\" must be [r, g, b], each 0 to 1");
        label.colour = {colour[0].get<double>(), colour[1].get<double>(), colour[2].get<double>()};
        if (e.contains("opacity")) {
            if (!unit(e["opacity"]))
                throw core::InputError(file + ": " + where + ": \"opacity\" must be a number 0 to 1");
            label.opacity = e["opacity"].get<double>();
        }
        parsed.labels.push_back(std::move(label));
    };
    const auto& labels = json["labels"];
    if (labels.is_array()) {
        for (std::size_t i = 0; i < labels.size(); ++i)
            entry(labels[i], std::nullopt, "labels[" + std::to_string(i) + "]");
    } else {
        for (const auto& [key, value] : labels.items()) {
            const std::string where = "labels[\"" + printable(key) + "\"]";
            const auto id = wholeNumber(key);
            if (!id || *id < 0 || *id > core::kMaxLabelId)
                throw core::InputError(file + ": " + where + ": a key must be a label id, a whole number 0 to " +
                                       std::to_string(core::kMaxLabelId));
            entry(value, static_cast<int>(*id), where);
        }
    }
    return parsed;
}

// ---- Files --------------------------------------------------------------------------------------

Parsed parseFile(const fs::path& path)
{
    const std::string file = path.string();
    const std::string bytes = core::readTextFile(path, "colour table");
    std::string_view text = bytes;
    if (text.substr(0, 3) == "\xef\xbb\xbf")  // a UTF-8 byte order mark, as Windows editors write
        text.remove_prefix(3);
    const std::size_t binary = firstBinaryByte(text);
    Parsed parsed;
    if (binary != std::string_view::npos && lowerExtension(path) == ".lut") {
        parsed = parseMricronLut(bytes, file);
    } else if (binary != std::string_view::npos) {
        throw core::InputError(file + ": not text (a control byte at offset " + std::to_string(binary) +
                               "); a binary MRIcron colour table must be named .lut");
    } else {
        const auto first = std::find_if_not(text.begin(), text.end(), [](char c) { return isSpace(c) || c == '\n'; });
        parsed = first != text.end() && *first == '{' ? parseJson(std::string(text), file) : parseText(text, file);
    }
    if (parsed.labels.empty())
        throw core::InputError(file + ": no labels in the colour table");
    if (std::all_of(parsed.labels.begin(), parsed.labels.end(), [](const core::Label& l) { return l.id == 0; }))
        throw core::InputError(file + ": no labels but the background (id 0)");
    for (core::Label& l : parsed.labels)
        if (l.name.empty())
            l.name = defaultName(l.id);
    return parsed;
}

core::LabelTable tableOf(Parsed parsed, const std::string& source)
{
    if (!parsed.coloured) {
        std::vector<int> ids;
        for (const core::Label& l : parsed.labels)
            ids.push_back(l.id);
        const core::LabelTable colours = core::LabelTable::generated(ids);
        for (core::Label& l : parsed.labels)
            if (const core::Label* c = colours.find(l.id))
                l.colour = c->colour;
    }
    return core::LabelTable(std::move(parsed.labels), source);
}

// MRIcron's pair: the ids and names of the .txt, the colours of the .lut.
core::LabelTable paired(const fs::path& lutPath, const Parsed& colours, const fs::path& txtPath, const Parsed& names)
{
    const std::string lut = lutPath.string(), txt = txtPath.string();
    if (!colours.coloured)
        throw core::InputError(lut + ": names without colours, which cannot colour the labels of " + txt);
    std::vector<const core::Label*> byId(core::kMaxLabelId + 1, nullptr);
    for (const core::Label& l : colours.labels)
        byId[static_cast<std::size_t>(l.id)] = &l;
    std::vector<core::Label> labels;
    for (const core::Label& n : names.labels) {
        if (n.id == 0)
            continue;
        const core::Label* c = byId[static_cast<std::size_t>(n.id)];
        if (!c)
            throw core::InputError(txt + ": label " + std::to_string(n.id) + " (" + n.name + ") has no colour in " + lut);
        labels.push_back({n.id, n.name, c->colour, c->opacity});
    }
    return core::LabelTable(std::move(labels), lut + " + " + txt);
}

// A file beside: there, and not a folder (a FIFO or a device is named, and refused, when read).
bool present(const fs::path& path)
{
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    return !ec && fs::exists(status) && !fs::is_directory(status);
}

fs::path partner(const fs::path& path, const char* extension) { return fs::path(path).replace_extension(extension); }

// One table file, with its MRIcron partner where it has one.
core::LabelTable readTable(const fs::path& path)
{
    const std::string ext = lowerExtension(path);
    if (ext == ".lut") {
        const fs::path txt = partner(path, ".txt");
        if (present(txt))
            return paired(path, parseFile(path), txt, parseFile(txt));
    }
    Parsed parsed = parseFile(path);
    if (!parsed.coloured && ext == ".txt") {
        const fs::path lut = partner(path, ".lut");
        if (present(lut))
            return paired(lut, parseFile(lut), path, parsed);
    }
    return tableOf(std::move(parsed), path.string());
}

}  // namespace

core::LabelTable loadLabelTable(const fs::path& path) { return tableOf(parseFile(path), path.string()); }

std::vector<fs::path> tablesBeside(const fs::path& labelVolume)
{
    fs::path volume = labelVolume;
    if (!volume.has_filename())  // "series/": a DICOM folder, named as a file
        volume = volume.parent_path();
    const std::string fileName = volume.filename().string();
    if (fileName.empty() || fileName == "." || fileName == "..")
        return {};
    const fs::path folder = volume.parent_path();
    const std::string full = lowerExtension(fileName) == ".gz" ? fs::path(fileName).stem().string() : fileName;
    const std::string bare = fs::path(full).stem().string();
    std::vector<fs::path> found;
    for (const std::string& name : {full + ".lut", full + ".txt", bare + ".lut", bare + ".txt", bare + ".ctbl",
                                    bare + ".json", bare + "_labels.txt"}) {
        const fs::path candidate = folder / name;
        if (name != fileName && std::find(found.begin(), found.end(), candidate) == found.end() && present(candidate))
            found.push_back(candidate);
    }
    return found;
}

std::optional<core::LabelTable> labelTableFor(const fs::path& labelVolume, const std::optional<fs::path>& given)
{
    if (given)
        return readTable(*given);
    const auto found = tablesBeside(labelVolume);
    if (found.empty())
        return std::nullopt;
    return readTable(found.front());
}

}  // namespace cornrow::datasets
