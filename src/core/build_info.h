// What a binary was built from, for the files that record where their numbers came from (a run's
// where.jsonl, a fitted encoder's metadata).
#pragma once

namespace lagea {

// `git describe --always --dirty` of the source tree at build time. The lagea binary links a
// generated definition (src/cli/build_commit.cmake); other binaries (tests) get "unknown".
const char* build_commit();

}  // namespace lagea
