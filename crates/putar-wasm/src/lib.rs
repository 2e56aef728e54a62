//! WebAssembly exports of putar for the web demo (being built: see issue 7).
