import { pageContext } from '../../viewport/pageContext';

/**
 * The context the lab compiles the students' programs in as they are written (the bindings table lists their active
 * names with it, the lab's warnings come from it): the page's one context, the shared renderer's. Only shaders and
 * programs are made in it, and deleted at once; no program is bound and no state three keeps is changed. Null without
 * WebGL2, or without a document.
 */
export function probeContext(): WebGL2RenderingContext | null {
  return pageContext()?.gl ?? null;
}
