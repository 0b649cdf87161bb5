// Every word the VLM is told, in one place (prompt_text.cc): instructions, the two few-shot
// examples (one failure, one success, from the paper's appendix), and the line templates the
// prompt builder fills in. Edit the text there; prompt.cc only assembles it.
#pragma once

namespace lagea::feedback::prompt_text {

extern const char* const kSystem;          // role and "output only JSON"
extern const char* const kSystemFreeform;  // role for free-form mode
extern const char* const kFewShotIntro;
extern const char* const kFewShotFailure;  // a complete failure reflection (JSON)
extern const char* const kFewShotSuccess;  // a complete success reflection (JSON)
// The same for Fetch episodes (50 steps, a 7-DoF arm pushing, sliding or carrying a block).
extern const char* const kFewShotFailureFetch;
extern const char* const kFewShotSuccessFetch;
extern const char* const kEpisode;  // fmt: {task} {instruction} {outcome} {length}
extern const char* const kHistory;  // fmt: {digest}
extern const char* const kTaxonomyIntro;
extern const char* const kSuccessCodeIntro;
extern const char* const kKeyFrames;  // fmt: {first} {last}
extern const char* const kSchemaIntro;
extern const char* const kSummary;
extern const char* const kFreeform;     // the free-form request
extern const char* const kFramesIntro;  // fmt: {count}
extern const char* const kFrameLabel;   // fmt: {step}
extern const char* const kFinal;        // after the frames
extern const char* const kRetry;        // fmt: {violations}

}  // namespace lagea::feedback::prompt_text
