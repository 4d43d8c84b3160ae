// Configuration on disk and in results: corca::Params <-> corca.proto.Config. A config file is a
// Config message in Protobuf text format; fields left out keep their defaults.
#pragma once

#include <string>

#include "common/config/params.h"
#include "common/map/input_error.h"
#include "io/proto/config.pb.h"

namespace corca::io {

proto::Config toProto(const Params& params);

// Overrides the fields of `params` that `config` sets. Throws InputError (source, 0, field: reason)
// on an unknown algorithm name or a value checkParams rejects.
Params applyConfig(const proto::Config& config, Params params, const std::string& source);

// Reads a text-format Config file over `base`. Syntax errors name the file and line.
Params loadConfigFile(const std::string& path, const Params& base);

// As applyConfig and loadConfigFile, without checkParams: for the command line, whose merged
// result of file and flags is what is checked (docs/cli.md), so that a valid flag may override
// an invalid value of the file. Unknown algorithm names and syntax errors still throw.
Params mergeConfig(const proto::Config& config, Params params, const std::string& source);
Params mergeConfigFile(const std::string& path, const Params& base);

// The InputError for `problem` ("field: reason", as checkParams gives it) found in config file
// `path`: at the line that set the field, or the file alone when no line sets it.
InputError configFileError(const std::string& path, const std::string& problem);

}  // namespace corca::io
