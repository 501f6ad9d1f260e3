#pragma once
// A lever: one setting, declared once (levers/registry.cpp), with everything each front end
// derives from it. A declaration names the field of Options it sets, its codec (how its value is
// read from and written as flag text and as JSON, with its range), its default, its help, the
// commands that take it, the modes it changes anything for, and whether it changes the picture.
// From that come: the parser and its refusals, --help and `help --markdown`, the `cornrow render`
// line the viewer copies, the viewer's state file (with the flags' own refusals), the bench's
// lists and its reference cache key, and the viewer's widgets. GL-free.
//
// Why not CLI11 (Debian's libcli11-dev): its parser would replace the forty lines of tokenising
// in parse.cpp, but every lever would still need the codec below for the forms CLI11 does not
// have (the bench's lists, the copied command line, the JSON state, the widgets), and its help
// formatter would be overridden to print the table the README holds. The codec is the registry.

#include "core/error.h"
#include "levers/options.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace cornrow::levers {

using Json = nlohmann::json;
// What a parsed value does to the options.
using Setter = std::function<void(Options&)>;

// Which of the forms carry a lever besides the flag: the frame (the copied render line and the
// viewer's state), the viewer's own state, or neither (outputs, a command's own files).
enum class Scope { Frame, Viewer, Output };

// The copied render line writes a lever always (where its mode uses it), or only when it differs
// from the default.
enum class Copy { Always, WhenChanged };

// A widget's range for one number of a lever (the viewer's sliders).
struct Slider {
    const char* label;
    double lo, hi;
    bool logarithmic = false;
};

// How a value of type T reads and writes (levers/codecs.h makes them). `parse` throws InputError
// "FLAG: expected ..., got '...'"; `format` gives the text that parses back to the same value;
// the JSON form is read back, unless the codec says otherwise, through the text and `parse`, so
// the state file is held to the flags' own ranges.
template <typename T> struct Codec {
    std::string syntax;  // as help shows it; empty for a switch (which also takes on|off)
    std::function<T(const std::string& flag, const std::string& text)> parse;
    std::function<std::string(const T&)> format;
    std::function<Json(const T&)> toJson;
    std::function<T(const Json&, const std::string& flag)> fromJson;  // empty: through jsonText and parse
    std::vector<std::string> choices;  // a choice's names, in order
    std::vector<Slider> sliders;
};

// Where a lever's value lives in Options.
template <typename T> struct Field {
    std::function<T(const Options&)> get;
    std::function<void(Options&, T)> set;
};

// The field a reference-returning accessor names: ref([](Options& o) -> auto& { return o.x; }).
template <typename F> auto ref(F access)
{
    using T = std::remove_cvref_t<decltype(access(std::declval<Options&>()))>;
    return Field<T>{[access](const Options& o) { return access(const_cast<Options&>(o)); },
                    [access](Options& o, T v) { access(o) = std::move(v); }};
}

// Where a repeated lever's values live: one per item of a list in Options (an overlay each).
// The list's head lever (`--overlay FILE`) adds an item each time it is given; a lever that
// qualifies it (`--overlay-op`, Declaration::after) sets the last item's. Each form carries the
// whole list: the copied line writes each item's head and then its qualifiers, the state file a
// JSON array per lever.
template <typename T> struct Indexed {
    std::function<std::size_t(const Options&)> count;
    std::function<T(const Options&, std::size_t)> get;
    std::function<void(Options&, std::size_t, T)> set;
    // The head only: makes the list `n` items long (new items at their defaults).
    std::function<void(Options&, std::size_t)> resize{};
    T defaultValue{};  // an item's value when this lever is not given for it
};

// Which modes a lever changes anything for.
using Modes = bool (*)(Mode);

// The declaration's words: what is said once about a lever, whatever its type.
struct Declaration {
    std::string name{};        // "--step"
    std::string benchName{};   // bench's plural spelling where the contract has one ("--steps")
    std::string help{};
    std::string defaultText{}; // help's words for the default; empty where there is none
    std::vector<Command> commands{};
    Modes usedBy = nullptr;
    Scope scope = Scope::Frame;
    // A lever of the picture: it changes the reference too, so bench renders one reference per
    // combination of these (the others, such as the mode and its sampling, share it).
    bool picture = false;
    Copy copy = Copy::WhenChanged;
    std::optional<core::Setting> setting{};  // the concept a refusal names
    bool single = false;       // bench takes one value, not a list (its folder, the reference step)
    std::string benchDefault{};  // the sweep bench makes when the flag is not given (else: the default)
    // A value other than the default that every command taking the lever accepts: the round-trip
    // test sets each lever to it.
    std::string example{};
    // The names a command takes of a choice where it takes fewer than all ("the viewer's modes").
    std::vector<std::pair<Command, std::vector<std::string>>> onlyChoices{};
    bool ownCommas = false;    // commas of its own in a value that is no list of numbers (a volume spec)
    // A repeated lever (Indexed): the head of a list, or with `after` the head it qualifies.
    bool repeated = false;
    std::string after{};
};

// A lever as every front end sees it: the declaration and its codec's operations on Options.
class Lever {
public:
    template <typename T> Lever(Declaration d, Codec<T> codec, Field<T> field);
    template <typename T> Lever(Declaration d, Codec<T> codec, Indexed<T> field);

    const Declaration& declaration() const { return d_; }
    const std::string& name() const { return d_.name; }
    const std::string& syntax() const { return syntax_; }
    // The syntax as `command` takes it (a choice narrowed by onlyChoices).
    std::string syntaxFor(Command command) const;
    bool isSwitch() const { return syntax_.empty(); }
    // Its value holds commas of its own: bench takes it repeated, not as a comma list.
    bool compound() const { return compound_; }
    bool takes(Command c) const;
    bool usedBy(Mode m) const { return d_.usedBy(m); }
    // The JSON key of the state file: the name without its dashes ("early-exit").
    std::string key() const { return d_.name.substr(2); }
    const std::vector<std::string>& choices() const { return choices_; }
    // The names `command` takes (all but where onlyChoices narrows them).
    std::vector<std::string> choicesFor(Command command) const;
    const std::vector<Slider>& sliders() const { return sliders_; }

    // The value `text` means to `command`, as what it does to the options; throws InputError
    // naming `flag` (the spelling given) for a value out of its range.
    Setter parse(Command command, const std::string& flag, const std::string& text) const;
    // The flag's text of the value in `options`; none for an optional field that is unset.
    std::optional<std::string> text(const Options& options) const;
    bool sameValue(const Options& a, const Options& b) const { return same_(a, b); }
    // A repeated lever: its text for each item, none where an item has its default.
    std::vector<std::optional<std::string>> itemTexts(const Options& options) const { return itemTexts_(options); }
    bool repeated() const { return d_.repeated; }
    Json toJson(const Options& options) const { return toJson_(options); }
    // Reads the JSON form into `options`; throws InputError naming `key` as the flags would.
    void fromJson(Options& options, const Json& value, const std::string& key) const { fromJson_(options, value, key); }

private:
    void checkChoice(Command command, const std::string& flag, const std::string& text) const;

    Declaration d_;
    std::string syntax_;
    bool compound_ = false;
    std::vector<std::string> choices_;
    std::vector<Slider> sliders_;
    std::function<Setter(const std::string& flag, const std::string& text)> parse_;
    std::function<std::optional<std::string>(const Options&)> text_;
    std::function<bool(const Options&, const Options&)> same_;
    std::function<Json(const Options&)> toJson_;
    std::function<void(Options&, const Json&, const std::string&)> fromJson_;
    std::function<std::vector<std::optional<std::string>>(const Options&)> itemTexts_ = [](const Options&) {
        return std::vector<std::optional<std::string>>{};
    };
};

// The text form of a JSON value, as a flag would carry it: a number exactly, a bool as on|off,
// a list comma-joined; what has no text form (an object, null) throws InputError naming `flag`.
std::string jsonText(const Json& value, const std::string& flag);

template <typename T> Lever::Lever(Declaration d, Codec<T> codec, Field<T> field)
    : d_(std::move(d)), syntax_(codec.syntax), choices_(codec.choices), sliders_(codec.sliders)
{
    compound_ = d_.ownCommas || codec.syntax.find(',') != std::string::npos;
    parse_ = [parse = codec.parse, set = field.set](const std::string& flag, const std::string& text) -> Setter {
        return [value = parse(flag, text), set](Options& o) { set(o, value); };
    };
    text_ = [format = codec.format, get = field.get](const Options& o) -> std::optional<std::string> {
        if constexpr (requires(T t) { t.has_value(); }) {
            const T value = get(o);
            if (!value)
                return std::nullopt;
        }
        return format(get(o));
    };
    same_ = [get = field.get](const Options& a, const Options& b) { return get(a) == get(b); };
    toJson_ = [toJson = codec.toJson, get = field.get](const Options& o) { return toJson(get(o)); };
    auto fromJson = codec.fromJson ? codec.fromJson : [parse = codec.parse](const Json& v, const std::string& flag) {
        return parse(flag, jsonText(v, flag));
    };
    fromJson_ = [fromJson, set = field.set](Options& o, const Json& v, const std::string& key) { set(o, fromJson(v, key)); };
}

template <typename T> Lever::Lever(Declaration d, Codec<T> codec, Indexed<T> field)
    : d_(std::move(d)), syntax_(codec.syntax), choices_(codec.choices), sliders_(codec.sliders)
{
    d_.repeated = true;
    d_.single = true;  // bench: one list, not a sweep
    compound_ = true;
    const bool head = d_.after.empty();
    parse_ = [parse = codec.parse, field, head, after = d_.after](const std::string& flag, const std::string& text) -> Setter {
        return [value = parse(flag, text), field, head, flag, after](Options& o) {
            const std::size_t n = field.count(o);
            if (head) {
                field.resize(o, n + 1);
                field.set(o, n, value);
            } else if (n == 0) {
                throw core::InputError(flag + ": qualifies the " + after + " given before it, and none was");
            } else {
                field.set(o, n - 1, value);
            }
        };
    };
    itemTexts_ = [format = codec.format, field](const Options& o) {
        std::vector<std::optional<std::string>> texts;
        for (std::size_t i = 0; i < field.count(o); ++i) {
            const T value = field.get(o, i);
            if constexpr (requires(T t) { t.has_value(); })
                if (!value) {
                    texts.emplace_back();
                    continue;
                }
            texts.push_back(value == field.defaultValue ? std::nullopt : std::optional<std::string>(format(value)));
        }
        return texts;
    };
    text_ = [](const Options&) -> std::optional<std::string> { return std::nullopt; };
    same_ = [field](const Options& a, const Options& b) {
        if (field.count(a) != field.count(b))
            return false;
        for (std::size_t i = 0; i < field.count(a); ++i)
            if (!(field.get(a, i) == field.get(b, i)))
                return false;
        return true;
    };
    toJson_ = [toJson = codec.toJson, field](const Options& o) {
        Json items = Json::array();
        for (std::size_t i = 0; i < field.count(o); ++i)
            items.push_back(toJson(field.get(o, i)));
        return items;
    };
    auto fromJson = codec.fromJson ? codec.fromJson : [parse = codec.parse](const Json& v, const std::string& flag) {
        return parse(flag, jsonText(v, flag));
    };
    fromJson_ = [fromJson, field, head, after = d_.after](Options& o, const Json& v, const std::string& key) {
        if (!v.is_array())
            throw core::InputError(key + ": expected a list, one value per item");
        if (head)
            field.resize(o, v.size());
        else if (v.size() > field.count(o))
            throw core::InputError(key + ": " + std::to_string(v.size()) + " values for " + std::to_string(field.count(o)) +
                                   " of " + after);
        for (std::size_t i = 0; i < v.size(); ++i)
            field.set(o, i, fromJson(v[i], key));
    };
}

}  // namespace cornrow::levers
