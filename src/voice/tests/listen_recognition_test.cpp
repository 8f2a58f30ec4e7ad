// Spoken commands to frames: audio synthesized here by espeak-ng (never recordings), recognised
// with the world's command grammar and parsed; silence, noise and another arena's commands must
// end in a question back, never in acting on a guess.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "errand/language/json.hpp"
#include "errand/language/language_file.hpp"
#include "errand/language/world_vocabulary.hpp"
#include "errand/voice/audio.hpp"
#include "errand/voice/listener.hpp"
#include "errand/voice/synthesizer.hpp"
#include "temp_folders.hpp"

namespace errand::voice {
namespace {

std::filesystem::path world(const std::string& name) { return language::default_world_dir().parent_path() / name; }

std::filesystem::path test_cache() {
  return std::filesystem::temp_directory_path() / ("errand_listen_test_cache_" + std::to_string(::getpid()));
}

std::unique_ptr<Listener> make_listener(const std::string& world_name,
                                        double shapes_doubt_from = RecognizerOptions{}.shapes_doubt_from,
                                        const std::filesystem::path& mllr = {}) {
  ListenerOptions options;
  options.recognizer.shapes_doubt_from = shapes_doubt_from;
  options.recognizer.mllr = mllr;
  options.recognizer.cache_dir = test_cache();
  options.recognizer.sampled_sentences = 2000;  // a small fallback model keeps the test quick
  options.model.shape_sentences = 3000;          // ... and so does a small language model
  options.model.clause_sentences = 1000;
  options.model.template_sentences = 6000;
  return std::make_unique<Listener>(language::vocabulary_for_world(world(world_name)),
                                    language::load_language_file(language::default_language_file()), options);
}

class Listening : public ::testing::Test {
 public:
  // The Incheon listener, for helpers outside the tests.
  static Listener& listener() { return *incheon_; }

 protected:
  static void SetUpTestSuite() { incheon_ = make_listener("incheon2026").release(); }
  static void TearDownTestSuite() {
    delete incheon_;
    incheon_ = nullptr;
    std::filesystem::remove_all(test_cache());
  }
  static Audio speak(const std::string& text) {
    Synthesizer synthesizer;
    return synthesizer.synthesize(text, VoiceSettings{});
  }
  static bool frames_match(const Understanding& understanding, const std::string& expected) {
    auto got = language::to_json(understanding.parse);
    std::string why;
    bool match = language::json_matches(nlohmann::json::parse(expected), got["steps"], &why);
    if (!match) ADD_FAILURE() << "heard '" << understanding.hearing.text << "': " << why;
    return match;
  }
  static Listener* incheon_;
};
Listener* Listening::incheon_ = nullptr;

TEST_F(Listening, SpokenCommandsBecomeTheirFrames) {
  auto take = incheon_->listen(speak("Take a plate from the tv stand and deliver it to Robin in the bedroom"));
  EXPECT_EQ(take.hearing.by, HeardBy::shapes);
  EXPECT_TRUE(take.parse.ok);
  EXPECT_TRUE(frames_match(take, R"([{"task": "grab", "object": "plate", "from": "tv stand"},
                                     {"task": "deliver", "to": {"name": "robin", "at": "bedroom"}, "object": "plate"}])"));
  // "mangostane" is in no dictionary: its pronunciation comes from espeak-ng.
  auto go = incheon_->listen(speak("Go to the bedroom then find a mangostane and get it and deliver it to me"));
  EXPECT_TRUE(go.parse.ok);
  EXPECT_TRUE(frames_match(go, R"([{"task": "navigate", "to": "bedroom"}, {"task": "find_object", "object": "mangostane"},
                                   {"task": "grab", "object": "mangostane"}, {"task": "deliver", "to": "me", "object": "mangostane"}])"));
  for (const auto& word : go.hearing.words) {
    EXPECT_GE(word.confidence, 0.0);
    EXPECT_LE(word.confidence, 1.0);
    EXPECT_LT(word.start, word.end);
  }
  EXPECT_GT(go.hearing.audio_seconds, 1.0);
  EXPECT_GT(go.hearing.cpu_seconds, 0.0);
}

TEST_F(Listening, ARewordedCommandIsHeardByTheLanguageModelNotForcedIntoAShape) {
  // No spoken shape starts with "please" or says "who is in": the shapes' best sentence fits
  // this audio far worse than a phone loop does, so the language model hears it, and its n-best
  // list is kept with the shapes' words last.
  auto reworded = incheon_->listen(speak("Please take the plate from the tv stand and then give it to Robin who is in the bedroom"));
  EXPECT_EQ(reworded.hearing.by, HeardBy::language_model) << reworded.hearing.text;
  ASSERT_GE(reworded.hearing.alternatives.size(), 2u);
  EXPECT_EQ(reworded.hearing.alternatives.back().by, HeardBy::shapes);
  EXPECT_TRUE(reworded.parse.ok) << reworded.hearing.text;
  const double limit = RecognizerOptions{}.shapes_misfit_limit;
  EXPECT_GT(reworded.hearing.shapes_misfit, limit) << reworded.hearing.text;
  ASSERT_FALSE(reworded.parse.steps.empty()) << reworded.hearing.text;
  EXPECT_EQ(reworded.parse.steps.front().task, "grab") << reworded.hearing.text;
  // The generator's wording of the same command fits a shape well.
  auto usual = incheon_->listen(speak("Take a plate from the tv stand and deliver it to Robin in the bedroom"));
  EXPECT_EQ(usual.hearing.by, HeardBy::shapes);
  EXPECT_GT(usual.hearing.shapes_misfit, 0.0);
  EXPECT_LT(usual.hearing.shapes_misfit, limit);
}

// Reworded commands the shapes cannot say end in the nearest shape, fitting only a little worse
// than a generator command does (misfit 18-24): "take the person wearing a white coat from the
// entrance to the shelf, please" as the shape "... to the sofa", "guide the person who is standing
// from the cabinet ..." as "... the person pointing to the left ...". Above 20 the language model
// hears them, above 15 it checks the shapes' words; acting on the shape would take the person to
// the wrong place or guide someone else. (The first fits by 18.1 when heard first in a process and
// by more after other commands: pocketsphinx's dither goes on from one utterance to the next.)
TEST_F(Listening, ARewordingForcedIntoANearShapeIsNotActedOnAsThatShape) {
  const double limit = RecognizerOptions{}.shapes_doubt_from;
  struct Said {
    const char* text;
    const char* frames;
  };
  for (const Said& said :
       {Said{"Take the person wearing a white coat from the entrance to the shelf, please.",
             R"([{"task": "guide", "person": {"clothing": {"color": "white", "garment": "coat"}}, "from": "entrance", "to": "shelf"}])"},
        Said{"Guide the person who is standing from the cabinet to the cabinet.",
             R"([{"task": "guide", "person": {"pose": "standing"}, "from": "cabinet", "to": "cabinet"}])"}}) {
    auto heard = incheon_->listen(speak(said.text));
    EXPECT_GT(heard.hearing.shapes_misfit, limit) << said.text << " heard as " << heard.hearing.text;
    const bool acted = heard.parse.ok && !heard.ask_back.needed();
    EXPECT_FALSE(acted && heard.hearing.by == HeardBy::shapes) << said.text << " heard as " << heard.hearing.text;
    if (acted) {
      EXPECT_TRUE(frames_match(heard, said.frames)) << said.text;
    }
  }
}

// Shapes whose misfit is over shapes_doubt_from (and within the limit) are heard by the language
// model too: its n-best list follows the shapes' words, which are acted on when it agrees. Here
// every misfit is in doubt; with the check off the same shapes come alone.
TEST_F(Listening, ShapesThatFitOnlyJustAreHeardByTheLanguageModelToo) {
  const std::string said = "Take a plate from the tv stand and deliver it to Robin in the bedroom";
  const char* frames = R"([{"task": "grab", "object": "plate", "from": "tv stand"}, {"task": "deliver", "to": {"name": "robin", "at": "bedroom"}}])";
  auto doubting = make_listener("incheon2026", 0.001);
  auto checked = doubting->listen(speak(said));
  EXPECT_EQ(checked.hearing.by, HeardBy::shapes) << checked.hearing.text;
  ASSERT_GE(checked.hearing.alternatives.size(), 2u);
  EXPECT_EQ(checked.hearing.alternatives.front().by, HeardBy::shapes);
  EXPECT_EQ(checked.hearing.alternatives.front().text, checked.hearing.text);
  EXPECT_EQ(checked.hearing.alternatives[1].by, HeardBy::language_model);
  EXPECT_FALSE(checked.ask_back.needed()) << checked.ask_back.question;
  EXPECT_TRUE(frames_match(checked, frames));
  // ... because the model heard the same command (not merely none).
  bool same = false;
  for (const auto& alternative : checked.hearing.alternatives) {
    if (alternative.by != HeardBy::language_model) continue;
    Hearing heard;
    heard.words = alternative.words;
    auto understood = doubting->understand(heard);
    same = same || (understood.parse.ok && language::to_json(understood.parse)["steps"] == language::to_json(checked.parse)["steps"]);
  }
  EXPECT_TRUE(same) << "no hypothesis of the model means what the shapes heard";

  auto trusting = make_listener("incheon2026", 0.0);
  auto alone = trusting->listen(speak(said));
  EXPECT_EQ(alone.hearing.by, HeardBy::shapes);
  EXPECT_TRUE(alone.hearing.alternatives.empty());
  EXPECT_TRUE(frames_match(alone, frames));
}

// The language model is sampled from data/voice/said.yaml, templates of how people ask a robot
// for things: waiting for a time or until someone comes is said in words no generator shape has.
// Without those templates "wait" is heard as "wave" and "thirty seconds" as "the peach".
TEST_F(Listening, WaitingIsHeardInTheWordsPeopleSayItIn) {
  auto time = incheon_->listen(speak("Wait for thirty seconds."));
  EXPECT_EQ(time.hearing.text, "wait for thirty seconds");
  auto until = incheon_->listen(speak("Wait at the exit until Robin arrives."));
  EXPECT_EQ(until.hearing.text.rfind("wait at the exit until robin", 0), 0u) << until.hearing.text;
}

// "No, from the refrigerator" after a pause: the shapes end in a shape that stretches "cabinet"
// over the correction, and their misfit, averaged over the command, stays under the limit.
// Acting on it would bring the coke from the cabinet; a word no one says for that long means
// the shapes do not fit, and what is heard instead is either the whole command or a question.
TEST_F(Listening, AWordStretchedOverACorrectionIsNotTakenForTheShape) {
  auto corrected = incheon_->listen(speak("Bring me a coke from the cabinet. No, from the refrigerator."));
  EXPECT_EQ(corrected.hearing.stretched_word, "cabinet") << corrected.hearing.text;
  EXPECT_NE(corrected.hearing.by, HeardBy::shapes) << corrected.hearing.text;
  const bool acted = corrected.parse.ok && !corrected.ask_back.needed();
  if (acted) {
    ASSERT_FALSE(corrected.parse.steps.empty());
    EXPECT_EQ(corrected.parse.steps.front().from, "refrigerator") << corrected.hearing.text;
  }
  // A command said in one go stretches no word.
  auto usual = incheon_->listen(speak("Bring me a coke from the cabinet"));
  EXPECT_TRUE(usual.hearing.stretched_word.empty()) << usual.hearing.text;
  EXPECT_EQ(usual.hearing.by, HeardBy::shapes);
}

// A synthesized command starts on its first sample, a segmenter's utterance 0.3 s before the
// speech with 0.7 s of the room after it, a file anything in between: the language model hears
// each framed alike (RecognizerOptions::sound_margin_seconds), and every search's word times are
// times in the audio given.
TEST_F(Listening, TheLanguageModelHearsAnUtteranceAlikeHoweverItWasCut) {
  const auto tight =
      speak("Please take the plate from the tv stand and then give it to Robin who is in the bedroom");
  Audio in_a_room = add_noise(make_silence(1.5, tight.sample_rate), -55, 21);
  append_audio(in_a_room, add_noise(tight, -55, 22));
  append_audio(in_a_room, add_noise(make_silence(1.0, tight.sample_rate), -55, 23));
  auto cut_tight = incheon_->listen(tight);
  auto cut_loose = incheon_->listen(in_a_room);
  ASSERT_EQ(cut_loose.hearing.by, HeardBy::language_model) << cut_loose.hearing.text;
  EXPECT_EQ(cut_tight.hearing.text, cut_loose.hearing.text);
  EXPECT_TRUE(frames_match(cut_loose, R"([{"task": "grab", "object": "plate", "from": "tv stand"},
                                          {"task": "deliver", "to": {"name": "robin", "at": "bedroom"}, "object": "plate"}])"));
  ASSERT_FALSE(cut_tight.hearing.words.empty());
  ASSERT_FALSE(cut_loose.hearing.words.empty());
  EXPECT_GE(cut_tight.hearing.words.front().start, 0.0);
  EXPECT_NEAR(cut_loose.hearing.words.front().start, cut_tight.hearing.words.front().start + 1.5, 0.2);
  EXPECT_LE(cut_loose.hearing.words.back().end, in_a_room.seconds());
  for (const auto& alternative : cut_loose.hearing.alternatives) {
    ASSERT_FALSE(alternative.words.empty());
    EXPECT_GT(alternative.words.front().start, 1.0) << alternative.text;
  }
  EXPECT_NEAR(cut_loose.hearing.audio_seconds, in_a_room.seconds(), 0.01)
      << "the real-time factor is of the audio given";
}

// The grammars hear an utterance cut to its sound: with the room's quiet before it, the shapes
// stretched their first word over it, and "meet" became "greet", whose /g/ closure passes for
// quiet (docs/voice.md, fifth session).
TEST_F(Listening, TheShapesHearAGeneratorCommandCutOutOfTheRoom) {
  for (const std::string text : {"Meet Robin in the bedroom and say your teams name",
                                 "Meet Adel in the living room and answer a quiz"}) {
    const auto tight = speak(text);
    Audio in_a_room = make_silence(0.3, tight.sample_rate);
    append_audio(in_a_room, tight);
    append_audio(in_a_room, make_silence(0.7, tight.sample_rate));
    auto heard = incheon_->listen(add_noise(in_a_room, -45, 31));
    EXPECT_EQ(heard.hearing.by, HeardBy::shapes) << heard.hearing.text;
    ASSERT_FALSE(heard.hearing.words.empty()) << text;
    EXPECT_EQ(heard.hearing.words.front().word, "meet") << heard.hearing.text;
    EXPECT_GT(heard.hearing.words.front().start, 0.2) << heard.hearing.text;
  }
}

TEST_F(Listening, SilenceIsAskedAgainWithNoFrames) {
  auto understanding = incheon_->listen(make_silence(2.0));
  EXPECT_TRUE(understanding.hearing.empty());
  EXPECT_TRUE(understanding.parse.steps.empty());
  EXPECT_FALSE(understanding.parse.ok);
  EXPECT_EQ(understanding.ask_back.reason, AskBack::Reason::nothing_heard);
  EXPECT_EQ(understanding.ask_back.question, "Please repeat the command.");
}

TEST_F(Listening, NoiseIsNeverActedOn) {
  auto understanding = incheon_->listen(make_noise(2.0, -30.0, 5));
  // Noise may sound like a word or two, but never like a whole command to act on.
  EXPECT_TRUE(understanding.ask_back.needed() || !understanding.parse.ok) << understanding.hearing.text;
}

TEST_F(Listening, NoAudioAtAllIsNothingHeard) {
  auto understanding = incheon_->listen(Audio{});
  EXPECT_EQ(understanding.ask_back.reason, AskBack::Reason::nothing_heard);
  // A quiet room (a faint hum, no speech) is no command either.
  auto hum = incheon_->listen(make_noise(1.5, -60.0, 9, NoiseColour::pink));
  EXPECT_TRUE(hum.hearing.empty()) << hum.hearing.text;
  EXPECT_EQ(hum.ask_back.reason, AskBack::Reason::nothing_heard);
}

TEST_F(Listening, AnotherArenasCommandIsNotTakenForThisArenasOne) {
  // Names of the care home are not in the Incheon grammar: whatever is heard is not the care
  // home's command.
  const std::string text = "Take a sticky notes from the armchair and deliver it to Kwame in the reception";
  const std::string expected = R"([{"task":"grab","object":"sticky notes","from":"armchair"},
                                   {"task":"deliver","to":{"name":"kwame","at":"reception"},"object":"sticky notes"}])";
  auto audio = speak(text);
  auto at_incheon = incheon_->listen(audio);
  auto got = language::to_json(at_incheon.parse);
  EXPECT_FALSE(language::json_matches(nlohmann::json::parse(expected), got["steps"]));
  EXPECT_EQ(at_incheon.hearing.text.find("kwame"), std::string::npos);
  // With the care home's world the grammar is regenerated and the same audio is understood.
  auto oakridge = make_listener("oakridge_care_home");
  EXPECT_NE(oakridge->grammar().key, incheon_->grammar().key);
  EXPECT_NE(oakridge->recognizer().cache_folder(), incheon_->recognizer().cache_folder());
  auto at_oakridge = oakridge->listen(audio);
  EXPECT_TRUE(frames_match(at_oakridge, expected));
}

TEST_F(Listening, AnUnsureNameIsConfirmedFirst) {
  Hearing hearing;
  hearing.by = HeardBy::grammar;
  for (const auto& [word, confidence] : std::vector<std::pair<std::string, double>>{
           {"bring", 0.9}, {"me", 0.9}, {"a", 0.9}, {"sponge", 0.2}, {"from", 0.9}, {"the", 0.9}, {"kitchen", 0.9}})
    hearing.words.push_back({word, confidence, 0, 0});
  auto understanding = incheon_->understand(hearing);
  EXPECT_TRUE(understanding.parse.ok);
  EXPECT_EQ(understanding.ask_back.reason, AskBack::Reason::unsure_name);
  EXPECT_EQ(understanding.ask_back.question, "Did you say the sponge?");
  ASSERT_FALSE(understanding.parse.corrections.empty());
  EXPECT_DOUBLE_EQ(understanding.parse.corrections.front().confidence, 0.2);

  for (auto& word : hearing.words) word.confidence = 0.95;
  auto sure = incheon_->understand(hearing);
  EXPECT_FALSE(sure.ask_back.needed());
  EXPECT_TRUE(sure.parse.corrections.empty());
}

TEST_F(Listening, AnUnsurePersonIsAskedAboutByName) {
  Hearing hearing;
  for (const auto& [word, confidence] : std::vector<std::pair<std::string, double>>{{"follow", 0.9}, {"robin", 0.1}})
    hearing.words.push_back({word, confidence, 0, 0});
  EXPECT_EQ(incheon_->understand(hearing).ask_back.question, "Did you say robin?");
}

TEST_F(Listening, AMissingSlotAsksTheParsersQuestion) {
  Hearing hearing;
  for (const auto& word : {"go", "to", "the"}) hearing.words.push_back({word, 0.9, 0, 0});
  auto understanding = incheon_->understand(hearing);
  EXPECT_FALSE(understanding.parse.ok);
  ASSERT_TRUE(understanding.ask_back.needed());
  EXPECT_FALSE(understanding.ask_back.question.empty());
}


namespace {
Hypothesis said(const std::string& text, double score, HeardBy by = HeardBy::language_model) {
  Hypothesis hypothesis;
  hypothesis.text = text;
  hypothesis.by = by;
  hypothesis.score_per_frame = score;
  std::istringstream in(text);
  double at = 0;
  for (std::string w; in >> w; at += 0.3) hypothesis.words.push_back({w, 1.0, at, at + 0.3});
  return hypothesis;
}
Hearing heard_as(std::vector<Hypothesis> alternatives) {
  Hearing hearing;
  hearing.words = alternatives.front().words;
  hearing.text = alternatives.front().text;
  hearing.by = alternatives.front().by;
  hearing.alternatives = std::move(alternatives);
  return hearing;
}
}  // namespace

// The n-best list is checked against meaning: a hypothesis with grounded frames beats a better
// scored one without ...
TEST_F(Listening, AHypothesisThatMakesGroundedFramesBeatsOneThatDoesNot) {
  auto understanding = incheon_->understand_best(heard_as({said("go to the the", -80), said("go to the kitchen", -81)}));
  EXPECT_EQ(understanding.hearing.chosen, 1u) << understanding.hearing.text;
  EXPECT_TRUE(understanding.parse.ok);
  EXPECT_FALSE(understanding.ask_back.needed()) << understanding.ask_back.question;
}

// ... but not one whose score is far below the best (the margin), nor words nobody agrees on.
TEST_F(Listening, MeaningsTheHypothesesDisagreeOnAreAskedAgain) {
  auto far = incheon_->understand_best(heard_as({said("go to tick the", -80), said("go to the kitchen", -500)}));
  EXPECT_EQ(far.hearing.chosen, 0u);
  EXPECT_FALSE(far.parse.ok);
  EXPECT_TRUE(far.ask_back.needed());

  auto split = incheon_->understand_best(heard_as({said("go to the kitchen", -80), said("go to the bedroom", -80.5),
                                                   said("go to the bathroom", -81), said("go to the bedroom please", -81)}));
  EXPECT_EQ(split.ask_back.reason, AskBack::Reason::unsure_meaning) << split.hearing.text;
  // Half of them is a coin flip; four in five are taken (min_agreement 0.8).
  auto half = incheon_->understand_best(
      heard_as({said("go to the kitchen", -80), said("go to the bedroom", -80.5),
                said("go to the kitchen please", -81), said("go to the living room", -81)}));
  EXPECT_EQ(half.ask_back.reason, AskBack::Reason::unsure_meaning) << half.hearing.text;
  auto most = incheon_->understand_best(
      heard_as({said("go to the kitchen", -80), said("go to the bedroom", -80.5),
                said("go to the kitchen please", -81), said("go to the kitchen now", -81),
                said("please go to the kitchen", -81.5)}));
  EXPECT_FALSE(most.ask_back.needed()) << most.ask_back.question;

  auto agreed = incheon_->understand_best(heard_as({said("go to the kitchen", -80), said("please go to the kitchen", -80.5),
                                                    said("go to the kitchen now", -81)}));
  EXPECT_FALSE(agreed.ask_back.needed()) << agreed.ask_back.question;
  EXPECT_TRUE(agreed.parse.ok);
}

// A shape that fits the audio badly is never acted on when the language model makes no command.
TEST_F(Listening, AMisfitShapeAloneIsAskedAgainNotActedOn) {
  auto understanding =
      incheon_->understand_best(heard_as({said("tick tock the", -80), said("go to the kitchen", 0, HeardBy::shapes)}));
  EXPECT_TRUE(understanding.ask_back.needed());
  EXPECT_EQ(understanding.ask_back.reason, AskBack::Reason::unsure_meaning);
}

// Shapes that fit the audio only just come with the language model's n-best list as a check
// (RecognizerOptions::shapes_doubt_from): acted on when the model hears the same command, or no
// command at all; asked again when it hears another ("take ... to the sofa", heard by the shapes
// for "... to the shelf").
TEST_F(Listening, ShapesThatFitOnlyJustAreActedOnOnlyWhenTheLanguageModelAgrees) {
  auto otherwise = incheon_->understand_best(heard_as({said("go to the kitchen", -50, HeardBy::shapes),
                                                       said("go to the bedroom", -80), said("go to the bedroom please", -81)}));
  EXPECT_EQ(otherwise.hearing.by, HeardBy::shapes);
  EXPECT_EQ(otherwise.ask_back.reason, AskBack::Reason::unsure_meaning) << otherwise.hearing.text;
  EXPECT_EQ(otherwise.ask_back.question, "Please repeat the command.");

  auto agrees = incheon_->understand_best(heard_as({said("go to the kitchen", -50, HeardBy::shapes),
                                                    said("go to the bedroom", -80), said("please go to the kitchen", -81)}));
  EXPECT_FALSE(agrees.ask_back.needed()) << "one of the model's hypotheses means the same: " << agrees.ask_back.question;
  EXPECT_EQ(agrees.hearing.text, "go to the kitchen");
  EXPECT_TRUE(frames_match(agrees, R"([{"task": "navigate", "to": "kitchen"}])"));

  auto silent = incheon_->understand_best(
      heard_as({said("go to the kitchen", -50, HeardBy::shapes), said("tick tock the", -80), said("go to tick", -81)}));
  EXPECT_FALSE(silent.ask_back.needed()) << "a model that makes no command says nothing against the shapes";
  EXPECT_TRUE(silent.parse.ok);

  // Each search's hypotheses are weighed against that search's own best: model hypotheses far
  // below the shapes' score but at the model's best still speak.
  auto own_scale = incheon_->understand_best(heard_as({said("go to the kitchen", -50, HeardBy::shapes),
                                                       said("go to the bedroom", -100), said("go to the bedroom please", -101)}));
  EXPECT_EQ(own_scale.ask_back.reason, AskBack::Reason::unsure_meaning) << own_scale.hearing.text;
  // A name the shapes are unsure of is not confirmed when the model hears another command.
  auto unsure = heard_as({said("go to the kitchen", -50, HeardBy::shapes), said("go to the bedroom", -80)});
  for (auto& w : unsure.alternatives.front().words)
    if (w.word == "kitchen") w.confidence = 0.1;
  unsure.words = unsure.alternatives.front().words;
  EXPECT_EQ(incheon_->understand_best(unsure).ask_back.reason, AskBack::Reason::unsure_meaning);

  // A hypothesis of the model far below its best (the meaning margin) is no evidence either way.
  auto far = incheon_->understand_best(heard_as({said("go to the kitchen", -50, HeardBy::shapes), said("tick tock the", -80),
                                                 said("go to the bedroom", -500)}));
  EXPECT_FALSE(far.ask_back.needed()) << far.ask_back.question;
}

// The words of one hypothesis understood, every word sure but `unsure`, heard with `confidence`.
Understanding understood_with(const std::string& text, const std::string& unsure, double confidence) {
  auto hearing = heard_as({said(text, -80)});
  hearing.alternatives.clear();
  for (auto& w : hearing.words)
    if (w.word == unsure) w.confidence = confidence;
  return Listening::listener().understand(hearing);
}

// A verb decides what is done, and a filler is dropped: heard with a confidence below the
// threshold (0.6: more than half the hypotheses agree), either is a guess about the words said
// there, and the command is asked again.
TEST_F(Listening, AGuessedVerbOrFillerIsAskedAgainNotActedOn) {
  auto with = understood_with;
  // Most hypotheses hearing another word there ("okay" at 0.2, heard for "tell jane").
  auto filler = with("okay what is on the counter", "okay", 0.2);
  EXPECT_EQ(filler.ask_back.reason, AskBack::Reason::unsure_word) << filler.ask_back.question;
  EXPECT_EQ(filler.ask_back.word, "okay");
  EXPECT_EQ(filler.ask_back.question, "Please repeat the command.");
  auto verb = with("follow the person in the kitchen", "follow", 0.2);
  EXPECT_EQ(verb.ask_back.reason, AskBack::Reason::unsure_word) << verb.ask_back.question;
  EXPECT_EQ(verb.ask_back.word, "follow");
  // A verb half the hypotheses hear otherwise is a coin flip on what is done; a filler or
  // connective as unsure changes less, and is acted on.
  EXPECT_EQ(with("follow the person in the kitchen", "follow", 0.45).ask_back.reason,
            AskBack::Reason::unsure_word);
  EXPECT_FALSE(with("okay go to the kitchen", "okay", 0.45).ask_back.needed());
  EXPECT_FALSE(with("go to the kitchen and find jane", "and", 0.45).ask_back.needed());

  // Heard surely, the same words are acted on; so are words of no consequence heard unsurely.
  for (const auto& [word, confidence] : std::vector<std::pair<std::string, double>>{{"okay", 0.9}, {"the", 0.2}}) {
    auto sure = with("okay go to the kitchen", word, confidence);
    EXPECT_FALSE(sure.ask_back.needed()) << word << ": " << sure.ask_back.question;
    EXPECT_TRUE(sure.parse.ok);
  }
  EXPECT_FALSE(with("follow the person in the kitchen", "follow", 0.9).ask_back.needed());
  // A filler or verb word inside a name is the name's: confirmed, not asked again.
  auto gesture = with("follow the person raising their left arm in the kitchen", "left", 0.2);
  EXPECT_EQ(gesture.ask_back.reason, AskBack::Reason::unsure_name) << gesture.ask_back.question;
  // Of two hypotheses that mean the same, the one without the guessed filler is taken.
  auto hearing = heard_as({said("okay go to the kitchen", -80), said("go to the kitchen", -81)});
  hearing.alternatives.front().words.front().confidence = 0.2;
  auto best = incheon_->understand_best(hearing);
  EXPECT_EQ(best.hearing.chosen, 1u) << best.hearing.text;
  EXPECT_FALSE(best.ask_back.needed()) << best.ask_back.question;
}

// The words that give a command its structure decide it as much as its verb: a guessed "if" makes
// a condition, a guessed "no" a correction, a guessed "except" an exception, a guessed "don't"
// a negation, a guessed "but first" another order, a guessed "where is" a question, a guessed
// "from" a slot's role and a guessed "and" another step. Heard under the threshold, each is asked
// again; heard surely, the command is acted on.
TEST_F(Listening, AGuessedWordThatShapesTheCommandIsAskedAgain) {
  auto with = understood_with;
  const std::vector<std::pair<std::string, std::string>> shaped{
      {"if jane is in the kitchen tell her the time", "if"},
      {"bring me the coke no the pepsi", "no"},
      {"bring me a fruit except the lemon", "except"},
      {"dont bring me the milk", "dont"},
      {"go to the kitchen but first bring me the coke", "first"},
      {"where is the apple", "where"},
      {"take the apple from the dinner table", "from"},
      {"go to the kitchen and find jane", "and"}};
  for (const auto& [text, word] : shaped) {
    auto unsure = with(text, word, 0.2);
    EXPECT_EQ(unsure.ask_back.reason, AskBack::Reason::unsure_word)
        << text << ": " << unsure.ask_back.question;
    EXPECT_EQ(unsure.ask_back.question, "Please repeat the command.") << text;
    auto sure = with(text, word, 0.9);
    EXPECT_NE(sure.ask_back.reason, AskBack::Reason::unsure_word) << text;
  }
  EXPECT_FALSE(with("if jane is in the kitchen tell her the time", "if", 0.9).ask_back.needed());
  // An article heard unsurely decides nothing: "the" at 0.2 is acted on.
  EXPECT_FALSE(with("bring me the coke no the pepsi", "the", 0.2).ask_back.needed());
}

// Words the parser does not know, taken for a name or left out, make a command from a text ("learn
// Alyssa", "um"), but from a recogniser they are most often a garbled hypothesis: asked again,
// and a hypothesis that explains every word is taken over one that does not.
TEST_F(Listening, HeardWordsACommandLeavesUnexplainedAreAskedAgainNotActedOn) {
  auto named = incheon_->understand(heard_as({said("learn on the tv and living room", -80)}));
  ASSERT_TRUE(named.parse.ok) << "the parser takes the unknown word for a person's name";
  EXPECT_EQ(named.parse.unknown_names, std::vector<std::string>{"tv"});
  EXPECT_EQ(named.ask_back.reason, AskBack::Reason::unexplained_words) << named.ask_back.question;
  EXPECT_EQ(named.ask_back.question, "Please repeat the command.");

  auto skipped = incheon_->understand(heard_as({said("go to the kitchen and zorbly", -80)}));
  ASSERT_TRUE(skipped.parse.ok);
  EXPECT_EQ(skipped.parse.unknown_words, std::vector<std::string>{"zorbly"});
  EXPECT_EQ(skipped.ask_back.reason, AskBack::Reason::unexplained_words);

  // A name no step holds: the command rests on the other words alone, and the parse asks.
  auto dropped = incheon_->understand(
      heard_as({said("tail the person at the dishwasher but over the person at the cooking table", -80)}));
  EXPECT_FALSE(dropped.parse.ok);
  EXPECT_TRUE(dropped.ask_back.needed());
  EXPECT_EQ(dropped.parse.question, "I did not understand what 'cooking table' is for. What should I do?");
  auto count_dropped = incheon_->understand(heard_as({said("go me how many drinks on the cabinet", -80)}));
  EXPECT_FALSE(count_dropped.parse.ok) << language::to_json(count_dropped.parse);
  EXPECT_TRUE(count_dropped.ask_back.needed());
  // A verb that heads no step: the parse itself asks what it is for.
  auto verb_dropped = incheon_->understand(heard_as({said("can you to release where the toothpaste is", -80)}));
  EXPECT_TRUE(verb_dropped.ask_back.needed());
  EXPECT_FALSE(verb_dropped.parse.ok);
  // What a command says no to, or corrects, is left out on purpose.
  for (const char* text : {"go to the living room but dont greet jane", "bring me the coke no the pepsi",
                           "bring me a drink but not the milk"}) {
    auto said_no = incheon_->understand(heard_as({said(text, -80)}));
    EXPECT_FALSE(said_no.ask_back.needed()) << text << ": " << said_no.ask_back.question;
  }

  auto known = incheon_->understand(heard_as({said("learn jane", -80)}));
  EXPECT_FALSE(known.ask_back.needed()) << "a person the world knows is no guess: " << known.ask_back.question;

  auto best = incheon_->understand_best(heard_as(
      {said("go to the kitchen and zorbly", -80), said("go to the kitchen", -81), said("go to the kitchen now", -81)}));
  EXPECT_EQ(best.hearing.chosen, 1u) << best.hearing.text;
  EXPECT_FALSE(best.ask_back.needed()) << best.ask_back.question;
}

// Two unsure names: the robot asks for the command again instead of confirming guesses one by one.
TEST_F(Listening, TwoUnsureNamesAskForTheCommandAgain) {
  auto hearing = heard_as({said("bring the sponge to the kitchen", -80)});
  hearing.alternatives.clear();
  for (auto& w : hearing.words)
    if (w.word == "sponge" || w.word == "kitchen") w.confidence = 0.1;
  auto understanding = incheon_->understand(hearing);
  EXPECT_EQ(understanding.ask_back.reason, AskBack::Reason::unsure_names) << understanding.ask_back.question;
}

// An MLLR transform of the model's three streams of 13: A = I, every offset `shift`.
std::filesystem::path shifted_means(const std::string& name, double shift) {
  auto file =
      test_cache().parent_path() / ("errand_listen_" + name + "_" + std::to_string(::getpid()) + ".mllr");
  errand::testing::remove_at_exit(file);
  std::ofstream out(file);
  out << "1\n3\n";
  for (int stream = 0; stream < 3; ++stream) {
    out << "13\n";
    for (int i = 0; i < 13; ++i) {
      for (int j = 0; j < 13; ++j) out << (i == j ? "1 " : "0 ");
      out << "\n";
    }
    for (int i = 0; i < 13; ++i) out << shift << " ";
    out << "\n";
    for (int i = 0; i < 13; ++i) out << "1 ";
    out << "\n";
  }
  return file;
}

// A speaker adaptation reaches pocketsphinx: the identity transform hears what the model alone
// hears, one that moves every mean far away does not, and one for other feature streams is
// refused before pocketsphinx could read past them.
TEST_F(Listening, ASpeakerAdaptationIsAppliedAndChecked) {
  auto command = speak("Take a plate from the tv stand and deliver it to Robin in the bedroom");
  auto alone = incheon_->listen(command);
  auto same =
      make_listener("incheon2026", RecognizerOptions{}.shapes_doubt_from, shifted_means("identity", 0));
  EXPECT_EQ(same->listen(command).hearing.text, alone.hearing.text);
  auto moved =
      make_listener("incheon2026", RecognizerOptions{}.shapes_doubt_from, shifted_means("moved", 40));
  EXPECT_NE(moved->listen(command).hearing.text, alone.hearing.text);
  auto other = test_cache().parent_path() / ("errand_listen_other_" + std::to_string(::getpid()) + ".mllr");
  errand::testing::remove_at_exit(other);
  std::ofstream(other) << "1\n1\n1\n1\n0\n1\n";
  try {
    (void)make_listener("incheon2026", RecognizerOptions{}.shapes_doubt_from, other);
    ADD_FAILURE() << "a transform of one stream of 1 was taken";
  } catch (const RecognizerError& error) {
    EXPECT_NE(std::string(error.what()).find("is for feature streams of lengths 1, but the acoustic model"),
              std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace errand::voice
