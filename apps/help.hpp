#pragma once
// The command line's help: the usage synopsis and one help text per command (what the
// command does, its arguments and options one per line, examples), kept apart from the
// argument parsing so that a command's text is edited in one table entry.

#include <ostream>
#include <string>
#include <vector>

namespace gremlins::app {

// The synopsis of every command (printed with usage errors and by `gremlins --help`).
const char* usage();

// True if `args` (a command's arguments) ask for its help: "--help" or "-h".
bool asks_for_help(const std::vector<std::string>& args);

// `gremlins --help`: the synopsis, one line per command and where to read more.
void print_overview(std::ostream& out);

// `gremlins help COMMAND` and `gremlins COMMAND --help`. False (nothing printed) if there
// is no such command.
bool print_help(const std::string& command, std::ostream& out);

// The commands that have a help text, in the order of the synopsis.
std::vector<std::string> help_commands();

}  // namespace gremlins::app
