// The render command line of a frame (levers/command_line.h).

#include "levers/command_line.h"

#include "levers/registry.h"

#include <algorithm>
#include <cctype>
#include <string_view>

namespace cornrow::levers {

std::vector<std::string> renderCommandLine(const FrameOptions& frame)
{
    Options options;
    options.frame = frame;
    const Options defaults;
    std::vector<std::string> args;
    for (const Lever& l : registry()) {
        // A lever the mode ignores is left out: render would only warn about it.
        if (!l.takes(Command::Render) || l.declaration().scope != Scope::Frame || !l.usedBy(frame.mode))
            continue;
        if (l.repeated()) {
            // Each item's head, then the levers that qualify it where they differ from their default.
            if (!l.declaration().after.empty())
                continue;
            const auto heads = l.itemTexts(options);
            for (std::size_t i = 0; i < heads.size(); ++i) {
                args.insert(args.end(), {l.name(), heads[i].value_or("")});
                for (const Lever& q : registry())
                    if (q.declaration().after == l.name())
                        if (const auto texts = q.itemTexts(options); i < texts.size() && texts[i])
                            args.insert(args.end(), {q.name(), *texts[i]});
            }
            continue;
        }
        if (l.declaration().copy == Copy::WhenChanged && l.sameValue(options, defaults))
            continue;
        const std::optional<std::string> value = l.text(options);
        if (!value)
            continue;  // unset: render's default is the frame's
        args.push_back(l.name());
        if (!l.isSwitch())
            args.push_back(*value);
        else if (*value != "on")
            args.push_back(*value);
    }
    return args;
}

std::string shellLine(const std::vector<std::string>& args)
{
    std::string line;
    for (const std::string& a : args) {
        const bool plain = !a.empty() && std::all_of(a.begin(), a.end(), [](unsigned char c) {
            return std::isalnum(c) || std::string_view("_./:=,+-@%").find(static_cast<char>(c)) != std::string_view::npos;
        });
        std::string quoted = "'";
        for (char c : a)
            quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
        line += (line.empty() ? "" : " ") + (plain ? a : quoted + "'");
    }
    return line;
}

}  // namespace cornrow::levers
