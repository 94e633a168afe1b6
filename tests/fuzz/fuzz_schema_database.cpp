// libFuzzer target: an arbitrary file opened as a schema database (a corrupt or foreign file a
// user points --db at). Opening and reading either works or throws SchemaDatabaseError; the
// file is never "repaired" into something else.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/schema/symbolic_action.hpp"
#include "core/schemadb/schema_database.hpp"
#include "core/schemadb/sqlite_handle.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace octamp;
  static const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("octamp-fuzz-db-" + std::to_string(::getpid()) + ".sqlite");
  std::filesystem::remove(file);
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    schemadb::OpenOptions options;
    options.sync_to_disk = false;
    const schemadb::SchemaDatabase db(file.string(), options);
    (void)db.size();
    (void)db.keys_for_action(schema::SymbolicAction{"pick-top", {"whiteb", "tablel"}});
    (void)db.find_by_label("none__pick-top_whiteb_tablel__place-top_whiteb_blueb");
    (void)db.refusals();
  } catch (const schemadb::SchemaDatabaseError&) {
  }
  std::filesystem::remove(file);
  std::filesystem::remove(file.string() + "-journal");
  return 0;
}
