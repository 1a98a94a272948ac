#pragma once
// Parsers for the text the kernel writes in proc/ and sys/. Pure: they take the text, never a
// path; a nullopt or an error string means the text was not what the kernel writes.

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <string_view>

namespace fsae::rt::readiness {

using CpuSet = std::set<int>;

// Highest CPU number accepted: the kernel's NR_CPUS ceiling (CONFIG_NR_CPUS max is 8192).
inline constexpr int kMaxCpu = 8191;

// A cpulist ("0-3,8,10-11"; "" and "(null)" = none, as nohz_full shows an empty mask).
[[nodiscard]] std::optional<CpuSet> parse_cpu_list(std::string_view text);
// A hex CPU mask in 32-bit groups, most significant first ("f", "00000000,0000000f").
[[nodiscard]] std::optional<CpuSet> parse_cpu_mask(std::string_view text);
// "0-2,5" for {0,1,2,5}; "none" for the empty set.
[[nodiscard]] std::string format_cpu_list(const CpuSet& cpus);

// The value of the last `key=` on a kernel command line; nullopt when the key is not there.
[[nodiscard]] std::optional<std::string> cmdline_value(std::string_view cmdline,
                                                       std::string_view key);
// The [bracketed] choice of a sysfs multiple-choice file ("always [madvise] never").
[[nodiscard]] std::optional<std::string> bracketed_choice(std::string_view text);
// A whole-text decimal integer (surrounding white space allowed).
[[nodiscard]] std::optional<std::int64_t> parse_integer(std::string_view text);

// The soft limit of one row of /proc/<pid>/limits ("Max realtime priority"): -1 = unlimited.
[[nodiscard]] std::optional<std::int64_t> soft_limit(std::string_view limits_text,
                                                     std::string_view row_name);
// The effective capability mask of /proc/<pid>/status ("CapEff:\t000001fffeffffff").
[[nodiscard]] std::optional<std::uint64_t> effective_capabilities(std::string_view status_text);
// Capability numbers from linux/capability.h.
inline constexpr int kCapIpcLock = 14;
inline constexpr int kCapSysNice = 23;

// Appends `item` to a list, `separator` between items.
void append_listed(std::string& list, std::string_view item, std::string_view separator = ", ");

// White space trimmed from both ends.
[[nodiscard]] std::string_view trim(std::string_view text);

}  // namespace fsae::rt::readiness
