// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Errors thrown by loaders and builders (never on a control path).
#include <stdexcept>
#include <string>

namespace sinew {

/// Base class of every exception sinew throws. The message names what is wrong and where.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A robot description (file or builder input) is malformed or inconsistent.
/// The message has the form "<source>: <element>: <problem>".
class ModelError : public Error {
 public:
  ModelError(const std::string& source, const std::string& element, const std::string& problem)
      : Error(source + ": " + element + ": " + problem) {}
};

/// A call was given arguments of the wrong size, an unknown name or an index out of range.
class ArgumentError : public Error {
 public:
  using Error::Error;
};

}  // namespace sinew
