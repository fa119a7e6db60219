#pragma once
// The CLI's verbs. Each verb lives in its own verb_<name>.cpp with a function
//   int run_<name>(const std::vector<std::string>& args)
// (args exclude the program and verb names) and is listed once in verbs.cpp.
// Verbs throw cm::InputError for bad input; main() prints it and exits with 2.
#include <boost/program_options.hpp>
#include <initializer_list>
#include <string>
#include <vector>

#include "core/output_files.h"

namespace cm::cli {

struct Verb {
  const char* name;
  int (*run)(const std::vector<std::string>& args);
  const char* summary;
};

const std::vector<Verb>& verbs();

// Runs the sub-verb args[0] of `verb` (e.g. "plan") from `table` with the remaining args; no
// args or --help lists the table (exit 2 and 0). An unknown name throws InputError.
int run_sub_verb(const std::string& verb, const std::vector<Verb>& table, const std::vector<std::string>& args);

// The value of --option as exactly `expected` finite numbers separated by commas (or spaces);
// throws InputError naming the option and the text otherwise.
std::vector<double> option_numbers(const boost::program_options::variables_map& vm, const std::string& option,
                                   size_t expected);

// "a,b,c" (12 significant digits): the default text of a comma-list option from the C++ option
// struct's values, the inverse of option_numbers.
std::string numbers_text(std::initializer_list<double> values);

// Parses args against options; prints usage + options and returns true when --help was given.
// Unknown options and bad values throw InputError.
bool parse_options(const std::vector<std::string>& args, const std::string& usage,
                   const boost::program_options::options_description& options,
                   boost::program_options::variables_map& vm,
                   const boost::program_options::positional_options_description* positional = nullptr);

// The paths of the given options among `options` (names without "--"), for OutputFiles: the run's
// inputs, or its planned outputs (stdout_allowed: "-" means standard output for these).
std::vector<NamedPath> option_paths(const boost::program_options::variables_map& vm,
                                    const std::vector<std::string>& options, bool stdout_allowed = false);

}  // namespace cm::cli
