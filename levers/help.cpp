// Help texts from the registry (levers/help.h).

#include "levers/help.h"

#include "levers/parse.h"
#include "levers/registry.h"

#include <sstream>

namespace cornrow::levers {

namespace {

// `text` in lines of at most `width` columns, each starting with `indent`.
std::string wrapped(const std::string& text, const std::string& indent, std::size_t width)
{
    std::string out, line;
    std::istringstream words(text);
    for (std::string word; words >> word;) {
        if (!line.empty() && indent.size() + line.size() + 1 + word.size() > width) {
            out += indent + line + "\n";
            line.clear();
        }
        line += (line.empty() ? "" : " ") + word;
    }
    return line.empty() ? out : out + indent + line + "\n";
}

// Markdown table cells: a | is a column break unless escaped.
std::string escapePipes(std::string text)
{
    for (std::size_t at = 0; (at = text.find('|', at)) != std::string::npos; at += 2)
        text.replace(at, 1, "\\|");
    return text;
}

std::string usage(Command command)
{
    if (command == Command::Render)
        return "usage: cornrow render [FLAGS]\n\n" + wrapped("Renders one frame headless into PNG, float TIFF and stats JSON.", "", 100);
    if (command == Command::Bench)
        return "usage: cornrow bench --out DIR [FLAGS]\n\n" +
               wrapped("Frame time and error against the CPU reference for every combination of the values given. Each lever "
                       "takes a comma list or is repeated; a value with commas of its own (--window, --clip, --volume) is one "
                       "item, so repeat the flag. Slicers take --slices when given, else --steps; a combination a mode cannot "
                       "render is refused and listed.", "", 100);
    return "usage: cornrow-view [SPEC] [FLAGS]\n\n" + wrapped("The desktop viewer, opened on the frame the flags describe.", "", 100);
}

}  // namespace

std::string helpText(Command command)
{
    std::ostringstream s;
    s << usage(command) << "\nflags (switches take no value, or on|off):\n";
    for (const Lever& l : registry()) {
        if (!l.takes(command))
            continue;
        const Declaration& d = l.declaration();
        std::string name = d.name;
        if (command == Command::Bench && !d.benchName.empty())
            name = d.benchName + " (or " + d.name + ")";
        const bool list = !takesOneValue(l, command);
        const std::string more = d.repeated ? (d.after.empty() ? " (repeatable)" : " (after " + d.after + ")")
                                 : !list         ? ""
                                 : l.compound()  ? " (repeatable)"
                                                 : ",...";
        const std::string syntax = l.isSwitch() ? (list ? " [on|off,...]" : "") : " " + l.syntaxFor(command) + more;
        std::string text = d.help;
        if (command == Command::Bench && !d.benchDefault.empty())
            text += " (default " + d.benchDefault + ")";
        else if (!d.defaultText.empty())
            text += " (default " + d.defaultText + ")";
        s << "  " << name << syntax << "\n" << wrapped(text, "      ", 100);
    }
    s << "\nexit codes: 0 success, 2 bad input or usage, 1 internal error\n";
    return s.str();
}

std::string flagTableMarkdown()
{
    std::ostringstream s;
    s << "| flag | value | default | render | bench | view | meaning |\n| --- | --- | --- | --- | --- | --- | --- |\n";
    for (const Lever& l : registry()) {
        const Declaration& d = l.declaration();
        const auto mark = [&](Command c) { return l.takes(c) ? "yes" : ""; };
        const std::string syntax = l.isSwitch() ? "on|off" : l.syntax();
        s << "| `" << d.name << "`" << (d.benchName.empty() ? "" : " (bench: `" + d.benchName + "`)") << " | "
          << escapePipes(syntax) << " | " << d.defaultText << (d.benchDefault.empty() ? "" : "; bench: " + d.benchDefault)
          << " | " << mark(Command::Render) << " | " << mark(Command::Bench) << " | " << mark(Command::View) << " | "
          << escapePipes(d.help) << " |\n";
    }
    return s.str();
}

}  // namespace cornrow::levers
