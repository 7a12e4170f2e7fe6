// The VR page's colours (0xRRGGBB). The shared entries are annotator/app/palette.py's PALETTE,
// the one palette of the desktop, review and VR front ends (tests/test_vr_hands.py checks that
// they are the same): red for a plane the labeler gave, grey for a starting pose nobody placed,
// blue for a model's suggestion nobody acted on, green for a person's saved plane beside the one
// being edited, amber for P0; nz takes its plane's colour. The rest are the headset's own.
export const PALETTE = {
  placed: 0xe22626,
  start: 0x8c8c8c,
  suggested: 0x286eeb,
  demonstrated: 0x19a055, // planes of the frame's other ROIs
  p0: 0xffaa00, // the P0 dot
  warning: 0xff6400, // the P0 dot while P0 is outside the crop sphere
  selected: 0xffd040, // the selected ROI's ring and tag
  decided: 0x70d070, // an ROI with a saved decision
  roi: 0xc8ccd2, // an ROI without one
  reach: 0x2f5f8f, // emissive glow of the scissors while a hand can grab them
};
