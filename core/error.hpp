// Error types. Exceptions are for bad input at the boundary and programming errors only; an
// ordinary "no solution" is a result value with a status (see solve_status.hpp).
#pragma once

#include <stdexcept>
#include <string>

namespace omtscan {

/// Base of every error omtscan throws on purpose; the CLI prints what() as one line.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A caller broke a precondition (bad argument to a function).
class InvalidArgument : public Error {
 public:
  using Error::Error;
};

/// Where in a file something went wrong. Line and column are 1-based; 0 means unknown.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  std::string str() const;  // "file:line:column", parts omitted when unknown
};

/// A file the toolkit reads is wrong (YAML config, TSPLIB, mesh, world, result file).
class InputError : public Error {
 public:
  InputError(SourceLocation where, const std::string& what);
  const SourceLocation& where() const { return where_; }

 private:
  SourceLocation where_;
};

/// A configuration is wrong: unknown key, wrong type, value out of range, unknown back-end.
class ConfigError : public InputError {
 public:
  ConfigError(SourceLocation where, std::string key, const std::string& what);
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

/// A name (back-end, scene, ...) that is not one of the valid choices.
class UnknownNameError : public Error {
 public:
  using Error::Error;
};

}  // namespace omtscan
