// The pieces every line-based file format of ltt shares (policy and teacher files): error
// locations, trimming, strict finite numbers, exact number printing, whole-file reads and
// writes that never leave a partial file behind.
#pragma once

#include <string>

namespace ltt {

// Throws ltt::Error("source:line: what").
[[noreturn]] void FailAt(const std::string& source, int line, const std::string& what);

// Without leading and trailing spaces, tabs and carriage returns.
std::string Trim(const std::string& s);

// The whole of `text` as a finite double; else ltt::Error "source:line: what 'text' is not a
// number" (or "... is not finite").
double ParseFiniteNumber(const std::string& source, int line, const std::string& what,
                         const std::string& text);

// Enough digits to read back the same double (%.17g).
std::string ExactNumber(double v);

// The file's bytes; ltt::Error "path: cannot open <what>" when it cannot be read.
std::string ReadTextFile(const std::string& path, const std::string& what);

// Fails early, before hours of work whose result could not be saved: throws ltt::Error
// "path: cannot write <what> here (is the folder there and writable?)" unless a file can be
// created beside `path` (the probe is removed again).
void CheckWritable(const std::string& path, const std::string& what);

// Writes through path + ".tmp" and a rename, so a failed write leaves no partial file.
// `what` names the file in errors, e.g. "policy file".
void WriteTextFileAtomically(const std::string& path, const std::string& text,
                             const std::string& what);

}  // namespace ltt
