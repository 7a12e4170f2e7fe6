// The VR page's colours (0xRRGGBB). The plane's colours are the desktop editor's
// (annotator/app/editor.py PLACED, UNPLACED, SUGGESTED): red for a plane the labeler gave, grey
// for a starting pose nobody placed, blue for a model's suggestion nobody acted on.
export const PALETTE = {
  placed: 0xe62828,
  start: 0x969696,
  suggested: 0x3c6eeb,
  nz: 0x28c83c, // the nz arrow
  p0: 0xe62828, // the P0 dot
  outside: 0xffa000, // the P0 dot while P0 is outside the crop sphere
  other: 0xf09696, // planes of the frame's other ROIs (the desktop's OTHER_LABEL)
  selected: 0xffd040, // the selected ROI's ring and tag
  decided: 0x70d070, // an ROI with a saved decision
  roi: 0xc8ccd2, // an ROI without one
  reach: 0x2f5f8f, // emissive glow of the scissors while a hand can grab them
};
