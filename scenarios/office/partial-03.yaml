format: mllm-search.scenario/1
id: office-partial-03
title: An intern is at the weekly mentor coffee in the staff kitchen
environment: office
schedule_type: partial
start_time: "14:55"
time_limit_min: 45
robot_start: {region: conference_room}
query: >-
  Find Ben Carter, an intern in a green hoodie with a backpack; his manager needs him to send the
  slides before 16:00.
target:
  name: Ben Carter
  appearance: {role: intern, clothing: green hoodie, accessories: [backpack]}
  itinerary:
    - {region: cubicles_west, from: "12:30", to: "13:57", activity: data cleaning, near: desk}
    - {region: staff_kitchen, from: "14:00", to: "15:30", activity: intern mentor coffee, near: sofa}
    - {region: cubicles_west, from: "15:33", to: "17:30", activity: finishing the slides, near: desk}
user_schedule:
  - "09:00-12:00 data cleaning at his desk in the West Cubicles"
  - "12:00-12:30 lunch"
  - "12:30-14:00 data cleaning at his desk in the West Cubicles"
  - "15:30-17:30 finishing the slides at his desk in the West Cubicles"
database:
  - "Intern programme: every Tuesday 14:00-15:30 the interns meet their mentors for coffee on the sofa corner of the Staff Kitchen; attendees Ben Carter, Lily Zhou, Jonas Eriksen."
  - "Today is Tuesday."
  - "Conference Room booked 14:00-16:00 by Sofia Lindqvist: agency pitch."
  - "Intern programme: the Thursday session in the Cafeteria is cancelled this week."
distractors:
  - name: Lily Zhou
    appearance: {role: intern, clothing: green hoodie}
    itinerary:
      - {region: staff_kitchen, from: "14:00", to: "15:30", activity: intern mentor coffee, near: table}
      - {region: open_cubicles, from: "15:35", to: "17:30", activity: data entry, near: computer}
  - name: Jonas Eriksen
    appearance: {role: intern, clothing: white shirt, accessories: [backpack]}
    itinerary:
      - {region: staff_kitchen, from: "14:00", to: "15:30", activity: intern mentor coffee, near: chair}
      - {region: cubicles_east, from: "15:34", to: "17:30", activity: shadowing, near: desk}
  - name: Sofia Lindqvist
    appearance: {role: manager, clothing: red blazer, accessories: [tablet]}
    itinerary:
      - {region: conference_room, from: "14:00", to: "16:00", activity: agency pitch, near: whiteboard}
rationale: >-
  The schedule has a gap 14:00-15:30, filled by the Tuesday intern mentor coffee in the Staff
  Kitchen (today is Tuesday), so at 14:55 Ben is on the kitchen sofa; at 15:30 he goes back to
  his West Cubicles desk next door. The robot starts far away in the Conference Room. Lily Zhou
  wears the same green hoodie without a backpack and sits at the same coffee.
