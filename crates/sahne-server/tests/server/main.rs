//! End-to-end tests of the render server: a real server on 127.0.0.1 (port 0), real HTTP.

mod errors;
mod fair;
mod farm;
mod load;
mod pov;
mod render;
mod stream;
mod util;
mod web;
