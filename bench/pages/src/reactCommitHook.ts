// A minimal React DevTools hook, installed before React loads, that records for every commit of every React
// renderer on the page (react-dom, and r3f's reconciler inside each canvas) the named components that rendered.
// A fiber rendered in a commit when it carries React's PerformedWork flag and is not the very object seen in the
// previous commit (a subtree React bailed out of keeps its old fiber objects and their old flags).
import type { CommitRecord } from './benchTypes';

interface Fiber {
  type: unknown;
  flags: number;
  child: Fiber | null;
  sibling: Fiber | null;
  alternate: Fiber | null;
}

interface FiberRoot {
  current: Fiber;
}

const PERFORMED_WORK = 1;
const records: CommitRecord[] = [];
const identity = new WeakMap<Fiber, object>();
const lastSeen = new WeakMap<object, Fiber>();
let renderers = 0;

function nameOf(type: unknown): string | null {
  if (typeof type === 'function') {
    const fn = type as { displayName?: string; name?: string };
    return fn.displayName || fn.name || null;
  }
  if (typeof type === 'object' && type !== null) {
    const wrapper = type as { displayName?: string; render?: unknown; type?: unknown };
    if (wrapper.displayName) return wrapper.displayName;
    if (wrapper.render) return nameOf(wrapper.render); // forwardRef
    if (wrapper.type) return nameOf(wrapper.type); // memo
  }
  return null;
}

function walk(root: Fiber, record: CommitRecord): void {
  const stack: [Fiber, boolean][] = [[root, false]];
  while (stack.length > 0) {
    const [fiber, inPanel] = stack.pop() as [Fiber, boolean];
    let id = identity.get(fiber) ?? (fiber.alternate ? identity.get(fiber.alternate) : undefined);
    if (!id) id = {};
    identity.set(fiber, id);
    if (fiber.alternate) identity.set(fiber.alternate, id);
    const fresh = lastSeen.get(id) !== fiber;
    lastSeen.set(id, fiber);
    const name = nameOf(fiber.type);
    const isComponent = typeof fiber.type === 'function' || (typeof fiber.type === 'object' && fiber.type !== null);
    const panel = inPanel || name === 'LevaPanel';
    if (fresh && isComponent && (fiber.flags & PERFORMED_WORK) !== 0)
      (panel ? record.panel : record.other).push(name ?? '(anonymous)');
    if (fiber.sibling) stack.push([fiber.sibling, inPanel]);
    if (fiber.child) stack.push([fiber.child, panel]);
  }
}

const hook = {
  supportsFiber: true,
  isDisabled: false,
  renderers: new Map<number, unknown>(),
  inject(internals: unknown): number {
    renderers++;
    hook.renderers.set(renderers, internals);
    return renderers;
  },
  onCommitFiberRoot(renderer: number, root: FiberRoot): void {
    const record: CommitRecord = { renderer, panel: [], other: [] };
    walk(root.current, record);
    records.push(record);
  },
  onCommitFiberUnmount(): void {},
  onPostCommitFiberRoot(): void {},
  onScheduleFiberRoot(): void {},
  checkDCE(): void {},
};

(window as unknown as { __REACT_DEVTOOLS_GLOBAL_HOOK__: typeof hook }).__REACT_DEVTOOLS_GLOBAL_HOOK__ = hook;

/** The commits recorded so far (copied). */
export function commitRecords(): CommitRecord[] {
  return records.map((r) => ({ renderer: r.renderer, panel: r.panel.slice(), other: r.other.slice() }));
}
