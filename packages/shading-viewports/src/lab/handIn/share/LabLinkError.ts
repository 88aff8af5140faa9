/** A share link the lab cannot open; the message is one sentence for the student: what is wrong, what to do. */
export class LabLinkError extends Error {
  override readonly name = 'LabLinkError';
}
