#pragma once
// The unsaved-changes guard: what waits for the user's answer to "save the changes first?", and the answers.

namespace studio {

enum class GuardAction { kNone, kQuit, kOpen };
enum class GuardChoice { kSave, kDiscard, kCancel };

} // namespace studio
