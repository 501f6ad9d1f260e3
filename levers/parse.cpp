// Parsing through the registry (levers/parse.h).

#include "levers/parse.h"

#include "levers/registry.h"

#include <algorithm>
#include <regex>
#include <sstream>

namespace cornrow::levers {

namespace {

using core::InputError;

const char* commandName(Command c) { return c == Command::Render ? "render" : c == Command::Bench ? "bench" : "cornrow-view"; }

// The list items of one bench value: comma-separated, unless the value holds commas itself.
std::vector<std::string> listItems(const Lever& lever, const std::string& name, const std::string& text)
{
    if (lever.compound())
        return {text};
    std::vector<std::string> items;
    std::stringstream s(text);
    for (std::string item; std::getline(s, item, ',');)
        if (!item.empty())
            items.push_back(item);
    if (items.empty())
        throw InputError(name + ": expected a comma-separated list, got '" + text + "'");
    return items;
}

// The value of the flag at args[i] (`inline` after an =, if any): a switch takes on|off when it
// follows (bench: a list of them), else means on.
std::string valueOf(const Lever& lever, bool list, const std::string& name, const std::optional<std::string>& inlineValue,
                    const std::vector<std::string>& args, std::size_t& i)
{
    if (inlineValue)
        return *inlineValue;
    if (lever.isSwitch()) {
        static const std::regex onOffList("(on|off)(,(on|off))*");
        const bool follows = i + 1 < args.size() && (list ? std::regex_match(args[i + 1], onOffList)
                                                          : args[i + 1] == "on" || args[i + 1] == "off");
        return follows ? args[++i] : "on";
    }
    if (i + 1 >= args.size())
        throw InputError(name + ": needs a value");
    return args[++i];
}

}  // namespace

bool takesOneValue(const Lever& lever, Command command) { return command != Command::Bench || lever.declaration().single; }

ParsedArgs parseArgs(Command command, const std::vector<std::string>& args)
{
    ParsedArgs p;
    for (std::size_t i = 0; i < args.size(); ++i) {
        std::string name = args[i];
        if (name == "--help" || name == "-h") {
            p.help = true;
            continue;
        }
        if (name == "--version") {
            p.version = true;
            continue;
        }
        std::optional<std::string> inlineValue;
        if (const auto eq = name.find('='); name.starts_with("--") && eq != std::string::npos) {
            inlineValue = name.substr(eq + 1);
            name = name.substr(0, eq);
        }
        if (!name.starts_with("-")) {
            if (command != Command::View)
                throw InputError("'" + name + "': unexpected argument (flags start with --)");
            p.positional.push_back(name);
            continue;
        }
        const Lever* lever = findLever(command, name);
        if (!lever)
            throw InputError(name + ": unknown flag for " + std::string(commandName(command)) + " (see --help)");
        const bool list = !takesOneValue(*lever, command);
        if (!list && !lever->repeated() && p.given.contains(lever->name()))
            throw InputError(name + ": given twice");
        const std::string value = valueOf(*lever, list, name, inlineValue, args, i);
        if (list) {
            auto values = std::find_if(p.lists.begin(), p.lists.end(), [&](const auto& l) { return l.first == lever; });
            if (values == p.lists.end()) {
                p.lists.emplace_back(lever, std::vector<ParsedArgs::Value>{});
                values = p.lists.end() - 1;
            }
            for (const auto& item : listItems(*lever, name, value))
                values->second.push_back({item, lever->parse(command, name, item)});
        } else {
            lever->parse(command, name, value)(p.options);
            p.text[lever->name()] = value;
        }
        p.given.insert(lever->name());
    }
    return p;
}

std::vector<std::string> flagsWithoutEffect(const ParsedArgs& parsed, Mode mode)
{
    std::vector<std::string> unused;
    for (const Lever& l : registry())
        if (parsed.given.contains(l.name()) && !l.usedBy(mode) &&
            std::find(unused.begin(), unused.end(), l.name()) == unused.end())
            unused.push_back(l.name());
    return unused;
}

std::string describeRefusal(const core::SceneError& error, const ParsedArgs& parsed)
{
    std::string flags;
    for (const core::Setting s : error.settings())
        for (const Lever& l : registry())
            if (l.declaration().setting == s && (parsed.given.contains(l.name()) || l.name() == "--mode")) {
                const auto given = parsed.text.find(l.name());
                const std::string value = given != parsed.text.end() ? given->second : l.declaration().defaultText;
                flags += (flags.empty() ? "" : " with ") + l.name() + (l.isSwitch() && value == "on" ? "" : " " + value);
                break;
            }
    return (flags.empty() ? std::string() : flags + ": ") + error.what();
}

}  // namespace cornrow::levers
