// Proves WebKitGTK's MiniBrowser (Debian's, through WebKitWebDriver) draws the teapot as the reference renderer does, turns one viewport per drag, takes the keyboard journey (a turn, Home, the panel, a typed light), shows a 404 mesh's message and posts ready from a sandboxed cross-origin iframe; it does not test antialiasing, Safari on macOS or iOS, nor the console (WebDriver gives none there: the page records its own errors).
import { describeBrowserWithWebGL } from './browserSuite';
import { openWebKit } from './sessions';

describeBrowserWithWebGL('WebKitGTK MiniBrowser (WebGL 2 on llvmpipe)', 'webkit', openWebKit);
