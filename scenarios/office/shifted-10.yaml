format: mllm-search.scenario/1
id: office-shifted-10
title: Carpet cleaning in the private offices moves a manager's one-on-ones to the staff kitchen
environment: office
schedule_type: shifted
start_time: "16:20"
time_limit_min: 45
robot_start: {region: open_cubicles}
query: >-
  Find Carlos Mendes, the operations manager in a navy sweater with glasses and a notebook, and
  give him the keys for the company van.
target:
  name: Carlos Mendes
  appearance: {role: manager, clothing: navy sweater, accessories: [glasses, notebook]}
  itinerary:
    - {region: staff_kitchen, from: "15:55", to: "17:05", activity: one-on-ones at the table, near: table}
    - {region: cubicles_west, from: "17:08", to: "18:00", activity: email, near: desk}
user_schedule:
  - "13:00-15:45 vendor calls in his office in the Private Offices"
  - "16:00-17:00 one-on-ones with his team in his office in the Private Offices"
  - "17:00-18:00 email in his office in the Private Offices"
database:
  - "Facilities: carpet cleaning in the Private Offices 15:45-18:00; the rooms are closed and their occupants work elsewhere."
  - "Team chat 15:40 Carlos Mendes: 'office is closed for carpet cleaning, I'll do today's one-on-ones at the big table in the Staff Kitchen'."
  - "North Meeting Rooms booked 16:00-17:00 by Mark Stein: supplier call."
  - "Cafeteria: the coffee machines are descaled at 18:00."
distractors:
  - name: Andre Costa
    appearance: {role: manager, clothing: navy sweater, accessories: [notebook]}
    itinerary:
      - {region: open_cubicles, from: "16:00", to: "18:00", activity: planning, near: desk}
  - name: Mia Hoffmann
    appearance: {role: employee, clothing: pink blouse}
    itinerary:
      - {region: staff_kitchen, from: "16:00", to: "16:30", activity: one-on-one with Carlos, near: chair}
      - {region: cubicles_west, from: "16:33", to: "18:00", activity: desk work, near: desk}
  - name: Ivan Petrov
    appearance: {role: cleaner, clothing: teal uniform, accessories: [carpet cleaner]}
    itinerary:
      - {region: private_offices, from: "15:45", to: "18:00", activity: carpet cleaning, near: chair}
  - name: Mark Stein
    appearance: {role: manager, clothing: blue shirt}
    itinerary:
      - {region: meeting_rooms_north, from: "16:00", to: "17:00", activity: supplier call, near: desk}
rationale: >-
  The schedule keeps Carlos in his Private Offices room, but the offices are closed for carpet
  cleaning from 15:45 and his own message moves the one-on-ones to the Staff Kitchen table, where
  he is from 15:55 to 17:05. Andre Costa, near the robot's start, wears the same navy sweater and
  notebook but no glasses.
