#pragma once
/// \file json_text.h
/// JSON text pieces written straight into an output buffer (no JSON document in between, no
/// allocation once the buffer has grown): what the verdict lines of `check2d` and `check3d`
/// are made of (io/verdict_json.h).

#include <cstddef>
#include <string>
#include <string_view>

namespace poinsot {

/// appends the JSON number of `value`: the shortest digits that read back as `value`
/// (`std::to_chars`), laid out as nlohmann::json writes a double (so that the lines of
/// earlier versions are unchanged): "0.5", "2.0", "-0.0", "0.0001", "1e-05", "1.5e+20" (plain
/// decimals for decimal exponents -4 to 14, the exponent form with at least two exponent
/// digits otherwise).
/// A non-finite value is written as `null` (JSON has no NaN). Exact: the text reads back as
/// `value` bit for bit.
void append_json_number(std::string& out, double value);

/// The most characters `write_json_number` writes (a sign, 17 digits, a point, an exponent
/// "e-308": 24, rounded up).
inline constexpr std::size_t json_number_size = 32;

/// writes `value` as `append_json_number` does to `out` and returns the end of what it wrote
/// (no terminating NUL). \pre `out` has room for `json_number_size` characters.
char* write_json_number(char* out, double value);

/// appends `text` as a JSON string (quotes and escapes: `\"`, `\\`, `\n`, `\u001b` ...);
/// invalid UTF-8 is replaced by U+FFFD, as nlohmann::json's `error_handler_t::replace` does.
void append_json_string(std::string& out, std::string_view text);

}  // namespace poinsot
