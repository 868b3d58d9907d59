//! Magic Rays: the platform-free core of a Wolfenstein 3D-style ray caster.
//!
//! Everything here is `no_std`, free of `unsafe`, floating point and allocation, so the very
//! same code renders a frame into the DOS program's VGA buffer and into the host tests' mock
//! VGA. The platform (DOS start-up, VGA, keyboard, timer) lives in the binary's `dos` module
//! and talks to the core only through [`screen::Screen`], [`pack::ByteSource`] and
//! the game's `Controls`.
//!
//! The stages of a frame, in order: [`render::clear`] (floor and ceiling), [`render::walls`]
//! (one ray per column through [`raycast`]), [`render::sprites`] (billboards clipped against
//! the walls' depth), then the platform presents it. [`world`] holds what a level has
//! besides walls (doors, push-walls, things, enemies) and moves it tic by tic.
#![no_std]
// The DOS build is optimised for size (the code segment is 64 KiB); the per-column hot path
// asks for speed instead, function by function.
#![feature(optimize_attribute)]
#![forbid(unsafe_code)]
#![deny(clippy::float_arithmetic)]

pub mod camera;
pub mod cli;
pub mod config;
pub mod controls;
pub mod demo;
pub mod digitised;
pub mod fixed;
pub mod game;
pub mod hardware;
pub mod hash;
pub mod hud;
pub mod map;
pub mod menu;
pub mod mock_vga;
pub mod music;
pub mod pack;
pub mod pointer;
pub mod program_file;
pub mod random;
pub mod raycast;
pub mod render;
pub mod save;
pub mod scenes;
pub mod scores;
pub mod screen;
pub mod screenshot;
pub mod session;
pub mod sound;
pub mod sound_cards;
pub mod texture;
pub mod things;
pub mod trig;
pub mod typing;
pub mod view;
pub mod world;
