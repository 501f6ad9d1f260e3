// Levers as JSON (levers/state_json.h).

#include "levers/state_json.h"

#include "core/json_text.h"
#include "core/text_file.h"
#include "levers/registry.h"

namespace cornrow::levers {

namespace {

bool saved(const Lever& l, Command command)
{
    return l.takes(command) && l.declaration().scope != Scope::Output;
}

const char* section(Scope scope) { return scope == Scope::Frame ? "frame" : "viewer"; }

[[noreturn]] void refuseKey(const std::string& source, const std::string& key, const std::string& why)
{
    throw core::InputError(source + ": view state key '" + key + "': " + why);
}

}  // namespace

Json leversJson(const Options& options, Command command)
{
    Json json{{"format", kStateFormat}, {"version", kStateVersion}, {"frame", Json::object()}, {"viewer", Json::object()}};
    for (const Lever& l : registry())
        if (saved(l, command))
            json[section(l.declaration().scope)][l.key()] = l.toJson(options);
    return json;
}

Options readLeversJson(const std::string& text, const std::string& source, Command command, const Options& base)
{
    Json json = core::parseJsonText(text, source);
    if (!json.is_object())
        throw core::InputError(source + ": expected a JSON object");
    if (!json.contains("version") || json["version"] != kStateVersion)
        throw core::InputError(source + ": not a view state of version " + std::to_string(kStateVersion) +
                               (json.contains("frame") ? " (written by an older cornrow-view: its keys were not the "
                                                         "flags' names; save the view again)"
                                                       : ""));
    Options options = base;
    for (const auto& [name, value] : json.items()) {
        if (name == "format" || name == "version")
            continue;
        if (name != "frame" && name != "viewer")
            refuseKey(source, name, "not a key of a view state (frame, viewer)");
        if (!value.is_object())
            refuseKey(source, name, "expected an object");
        for (const auto& [key, item] : value.items()) {
            const std::string where = name + "." + key;
            const Lever* lever = findLever(command, "--" + key);
            if (!lever || !saved(*lever, command) || section(lever->declaration().scope) != name)
                refuseKey(source, where, "no such setting of " + name);
            try {
                lever->fromJson(options, item, "--" + key);
                // The command's own narrowing (the viewer's modes) holds in the file too.
                if (!lever->declaration().onlyChoices.empty())
                    if (const auto t = lever->text(options))
                        lever->parse(command, "--" + key, *t);
            } catch (const core::InputError& e) {
                std::string why = e.what();
                const std::string flag = "--" + key + ": ";
                refuseKey(source, where, why.starts_with(flag) ? why.substr(flag.size()) : why);
            }
        }
    }
    return options;
}

}  // namespace cornrow::levers
