// libFuzzer target: the knowledge-base notation of schemata (paper Sec. III-A). Only schemata or
// a KnowledgeBaseError may come out.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/schema/knowledge_base.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace octamp;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    (void)schema::parse_knowledge_base(text, "kb.txt");
  } catch (const schema::KnowledgeBaseError&) {
  }
  return 0;
}
