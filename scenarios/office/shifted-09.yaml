format: mllm-search.scenario/1
id: office-shifted-09
title: A design review is brought forward and held in the CEO's office
environment: office
schedule_type: shifted
start_time: "13:45"
time_limit_min: 45
robot_start: {region: back_lobby}
query: >-
  Find Emma Clarke, the design lead in a black turtleneck with round glasses, and give her the
  printed logo proofs for the review.
target:
  name: Emma Clarke
  appearance: {role: designer, clothing: black turtleneck, accessories: [round glasses]}
  itinerary:
    - {region: open_cubicles, from: "13:00", to: "13:25", activity: design work, near: desk}
    - {region: executive_office, from: "13:30", to: "14:35", activity: design review with the CEO, near: chair}
    - {region: open_cubicles, from: "14:40", to: "17:00", activity: design work, near: desk}
user_schedule:
  - "09:00-12:00 design work at her desk in the Open Cubicles"
  - "12:00-13:00 lunch in the Cafeteria"
  - "13:00-15:00 design work at her desk in the Open Cubicles"
  - "15:00-16:00 logo design review with the CEO in the Central Meeting Rooms"
database:
  - "12:40 Calendar change: the logo design review (Emma Clarke, Margaret Okafor) is moved forward from 15:00 to 13:30 because the CEO flies at 16:00; it is held in the Executive Office."
  - "Central Meeting Rooms: the 15:00-16:00 booking for the logo design review is released."
  - "Central Meeting Rooms booked 13:00-14:30 by Lena Fischer: roadmap workshop."
  - "Open Cubicles: the plant watering service comes on Wednesdays."
distractors:
  - name: Zoe Martin
    appearance: {role: designer, clothing: black turtleneck}
    itinerary:
      - {region: open_cubicles, from: "13:00", to: "17:00", activity: design work, near: desk}
  - name: Margaret Okafor
    appearance: {role: executive, clothing: navy suit, accessories: [pearl necklace]}
    itinerary:
      - {region: executive_office, from: "13:00", to: "15:30", activity: design review and packing, near: desk}
  - name: Lena Fischer
    appearance: {role: manager, clothing: mint green blouse, accessories: [laptop]}
    itinerary:
      - {region: meeting_rooms_central, from: "13:00", to: "14:30", activity: roadmap workshop, near: whiteboard}
rationale: >-
  The schedule has Emma at her Open Cubicles desk until 15:00, but the review with the CEO was
  moved forward to 13:30 and into the Executive Office, so at 13:45 she is there until about
  14:35. Zoe Martin at the Open Cubicles is a designer in the same black turtleneck without
  glasses; the Central Meeting Rooms booking at this time is someone else's.
