#pragma once
// CharacterEdits — the fine-grained changes of a stored character that the studio's undo commands and
// `coart character …` make (core/render/CharacterEditing.h has the changes themselves). Each call is one
// transaction: it loads the stored character, applies the change, validates the whole character
// (validateCharacter) and writes its document with only the images that changed encoded anew — one region's
// mask and samples, one sample, or none (CharacterStore::save). An edit that would make the character invalid throws coart::Error naming the project,
// the character and the problem, and writes nothing. Each returns the character as now stored, so a caller that
// keeps it in memory (the studio's document) need not read it back.
#include "core/render/Character.h"
#include "db/Project.h"

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace coart::db {

/// Replaces the stored region of that name (placement, mask, states and samples; its muscles must not change).
Character setCharacterRegion(Project& project, long long character, const CharacterRegion& region);
/// Replaces a region's mask (placement-sized, non-empty).
Character setRegionMask(Project& project, long long character, const std::string& region, const cv::Mat1b& mask);
/// The compositing order: every region name once, bottom first.
Character setRegionOrder(Project& project, long long character, const std::vector<std::string>& order);
/// The width of the alpha ramp at every mask's edge (paper §6: 10 pixels), >= 0.
Character setCharacterFeather(Project& project, long long character, int pixels);
/// The number of states of one muscle of a region: new states hold placeholders, removed ones lose their samples.
Character setMuscleStates(Project& project, long long character, const std::string& region, int muscle, int states);
/// Every sample of one muscle of a region (states 1..n in order; n becomes its state count).
Character setMuscleSamples(Project& project, long long character, const std::string& region, int muscle,
                           const std::vector<StateSample>& samples);
/// One state's sample (its muscle and state say which slot).
Character setStateSample(Project& project, long long character, const std::string& region, const StateSample& sample);
/// Puts the placeholder (the neutral face under the placement) back into one state's slot.
Character clearStateSample(Project& project, long long character, const std::string& region, int muscle, int state);
/// One mouth shape's drawing (of the mouth area's size; the first one gives the character its default mouth area:
/// core setMouthDrawing).
Character setMouthDrawing(Project& project, long long character, MouthShape shape, const MouthDrawing& drawing);
/// The mouth area, its mask and every drawing as `mouth` has them (a move or resize of the area: core setMouthArea).
Character setMouthShapes(Project& project, long long character, const MouthShapes& mouth);
/// Removes one mouth shape's drawing (the slot is empty again).
Character clearMouthDrawing(Project& project, long long character, MouthShape shape);

} // namespace coart::db
