#include "feedback/prompt_text.h"

namespace lagea::feedback::prompt_text {

const char* const kSystem =
    "You are a careful critic of robot manipulation episodes. You are shown frames from one "
    "episode of a robot arm with a two-finger gripper and asked what went wrong and how to do "
    "better. Output only one JSON object that follows the given schema: no prose before or after "
    "it, no code fences.";

const char* const kSystemFreeform =
    "You are a careful critic of robot manipulation episodes. You are shown frames from one "
    "episode of a robot arm with a two-finger gripper and asked what went wrong and how to do "
    "better. Answer in plain sentences.";

const char* const kFewShotIntro = "Two examples of correct replies for other episodes:";

const char* const kFewShotFailure = R"json({"task": "door-open-v2", "outcome": "failure",
 "primary_error": {"code": "failed_grasp",
  "explanation": "The gripper did not close properly around the door handle, leading to a failed attempt to open the door."},
 "secondary_factors": ["insufficient_force"],
 "key_frame_indices": [160, 240],
 "suggested_fix": "Ensure the gripper closes tightly around the door handle and applies sufficient force.",
 "confidence": 0.9,
 "summary": "The agent failed to open the door as the gripper did not close properly around the handle, indicating a failed grasp."})json";

const char* const kFewShotSuccess = R"json({"task": "button-press-topdown-v2", "outcome": "success",
 "primary_error": {"code": "good_grasp", "explanation": "The gripper pressed the button straight down."},
 "secondary_factors": [],
 "key_frame_indices": [120, 180],
 "suggested_fix": "(n/a)",
 "confidence": 0.9,
 "summary": "The agent succeeded because it moved above the button and pressed it straight down, achieving the goal."})json";

const char* const kFewShotFailureFetch = R"json({"task": "FetchSlide-v4", "outcome": "failure",
 "primary_error": {"code": "drift_from_goal",
  "explanation": "The gripper struck the puck too hard and off-centre: it slid past the goal and came to rest to its left."},
 "secondary_factors": [],
 "key_frame_indices": [14, 31],
 "suggested_fix": "Line up behind the puck on the line through the goal and strike it more gently.",
 "confidence": 0.8,
 "summary": "The robot failed to slide the puck to the goal because it hit the puck too hard and off its line, so it overshot."})json";

const char* const kFewShotSuccessFetch =
    R"json({"task": "FetchPickAndPlace-v4", "outcome": "success",
 "primary_error": {"code": "good_grasp", "explanation": "The fingers closed around the block and held it while the arm lifted it to the goal."},
 "secondary_factors": [],
 "key_frame_indices": [12, 27],
 "suggested_fix": "(n/a)",
 "confidence": 0.9,
 "summary": "The robot succeeded because it grasped the block squarely and carried it straight to the goal in the air."})json";

const char* const kEpisode =
    "This episode:\n- task: {task}\n- instruction: {instruction}\n- observed outcome: {outcome} "
    "(as measured by the simulator; do not contradict it)\n- length: {length} steps";

const char* const kHistory = "Recent reflections for this task: {digest}";

const char* const kTaxonomyIntro =
    "Error taxonomy. For a failure choose exactly one primary code; list any other codes that "
    "contributed as secondary factors (or none):";

const char* const kSuccessCodeIntro = "For a success use the success code:";

const char* const kKeyFrames =
    "Cite 1 to 3 key frames: the step numbers (from the frame labels, {first}..{last}) where the "
    "decisive change happened.";

const char* const kSchemaIntro = "Your reply must be a JSON object matching this JSON Schema:";

const char* const kSummary =
    "The summary is one sentence saying what the robot did and why it succeeded or failed.";

const char* const kFreeform =
    "In two or three sentences, say what the robot did, what went wrong (if anything) and what it "
    "should do differently next time.";

const char* const kFramesIntro =
    "The episode's {count} frames follow, in order, each labelled with its step:";

const char* const kFrameLabel = "step {step}:";

const char* const kFinal = "Now write your reply for this episode.";

const char* const kRetry =
    "Your previous reply was rejected because:\n{violations}\nReply again with one corrected JSON "
    "object only.";

}  // namespace lagea::feedback::prompt_text
