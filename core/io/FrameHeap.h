#pragma once
// FrameHeap — glibc's heap kept for frame-sized buffers. A render, an analysis or a live preview allocates and frees
// the same few megabytes per frame (a character's layers premultiplied in float at its canvas size, resized,
// composited, converted to the encoder's pixels). glibc's malloc starts with a 128 kB mmap threshold and gives the
// top of its heap back to the kernel whenever more than 128 kB is free there, raising both (to the block's size
// and twice that) only after it frees a large mmapped block; so a run that had freed one big buffer first (a decoded sound of a minute) kept its heap,
// and a run that had not — `coart take render --silent`, `coart render` without `--audio` — returned and
// re-faulted its per-frame megabytes every frame: 3–5× the time, most of it page faults in the kernel
// (docs/lipsync.md, "Render time"). Setting the two thresholds to the values glibc's own rule reaches (32 MB
// for mmap, twice that kept free) at the start makes every run behave like the fast one.
namespace coart {

/// Call once at the start of main(), before any thread starts.
void keepHeapForFrames();

} // namespace coart
