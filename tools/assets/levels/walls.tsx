<?xml version="1.0" encoding="UTF-8"?>
<!-- The game's wall textures as a Tiled tileset in its XML format, for .tmx maps: tile n
     is wall texture n + 1. Written by hand to match walls.tsj (the art generator writes
     neither), so keep the two in step when a wall texture is added. -->
<tileset version="1.10" tiledversion="1.10.2" name="walls" tilewidth="64" tileheight="64" tilecount="8" columns="0">
 <grid orientation="orthogonal" width="1" height="1"/>
 <tile id="0">
  <image source="../textures/wall1.png" width="64" height="64"/>
 </tile>
 <tile id="1">
  <image source="../textures/wall2.png" width="64" height="64"/>
 </tile>
 <tile id="2">
  <image source="../textures/wall3.png" width="64" height="64"/>
 </tile>
 <tile id="3">
  <image source="../textures/wall4.png" width="64" height="64"/>
 </tile>
 <tile id="4">
  <image source="../textures/wall5.png" width="64" height="64"/>
 </tile>
 <tile id="5">
  <image source="../textures/wall6.png" width="64" height="64"/>
 </tile>
 <tile id="6">
  <image source="../textures/wall7.png" width="64" height="64"/>
 </tile>
 <tile id="7">
  <image source="../textures/wall8.png" width="64" height="64"/>
 </tile>
</tileset>
