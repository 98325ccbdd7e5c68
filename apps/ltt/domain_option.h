// The --domain flag of every command that builds a domain: NAME[:key=value,...], checked
// against the registry when parsed, so a bad name or parameter is a usage error naming the
// known domains and keys.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "ltt/core/error.h"
#include "ltt/registry/registry.h"

namespace ltt::cli {

inline CLI::Option* AddDomainOption(CLI::App* cmd, std::string& domain) {
  return cmd
      ->add_option("--domain", domain,
                   "Domain NAME[:key=value,...]: " + NameList(DomainNames()) +
                       " (ltt list shows their views and parameters)")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            try {
              MakeDomain(text);
            } catch (const Error& e) {
              return e.what();
            }
            return "";
          },
          "DOMAIN"))
      ->capture_default_str();
}

}  // namespace ltt::cli
