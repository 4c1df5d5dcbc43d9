<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.handview.HandView</id>
  <metadata_license>FSFAP</metadata_license>
  <project_license>BSD-3-Clause</project_license>
  <name>HandView Studio</name>
  <summary>Inspect 3D hand pose estimation with virtual view selection</summary>
  <description>
    <p>
      HandView estimates the 3D pose of a hand from a single depth image: the point cloud around the hand
      is rendered from 25 virtual cameras, an A2J network estimates the joints in every view, a confidence
      network scores the views, and the best views are fused into one pose.
    </p>
    <p>HandView Studio makes every step visible:</p>
    <ul>
      <li>the point cloud, the crop cube and the 25 cameras coloured by confidence</li>
      <li>a gallery of the rendered views with their joints, confidences and errors</li>
      <li>the choice of selector, number of views and fusion, answered at once</li>
      <li>a timeline with errors per frame, per-joint metrics and success curves</li>
      <li>annotation of failures, with corrected joints exported as ground truth</li>
      <li>a teaching mode that walks through the method stage by stage</li>
    </ul>
    <p>
      It ships a small trained model and a synthetic demo recording; the handview command line runs the
      same pipeline headless on CPU or CUDA.
    </p>
  </description>
  <launchable type="desktop-id">org.handview.HandView.desktop</launchable>
  <provides>
    <binary>handview-studio</binary>
    <binary>handview</binary>
  </provides>
  <categories>
    <category>Science</category>
    <category>ArtificialIntelligence</category>
  </categories>
  <keywords>
    <keyword>hand pose</keyword>
    <keyword>depth image</keyword>
    <keyword>point cloud</keyword>
  </keywords>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-18"/>
  </releases>
</component>
